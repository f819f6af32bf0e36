;;;; Prolog predicates about designators: desig-prop, their kinds, chains, timestamps and references.

(in-package #:cram-xform.designators)

(defun designator-of-type-p (object type)
  "True when OBJECT is a designator of TYPE (:object, :location, :action or :motion)."
  (and (designator-p object) (eq (designator-type object) type)))

(prolog:def-fact-group designators (desig-prop)
  ;; (desig-prop ?designator (?key ?value)): a property of the designator;
  ;; keys are keywords, as the a/an macros make them.
  (prolog:<- (desig-prop ?designator (?key ?value))
    (bound ?designator)
    (lisp-pred designator-p ?designator)
    (lisp-fun description ?designator ?properties)
    (member (?key ?value) ?properties))

  (prolog:<- (desig-class ?designator ?type)
    (bound ?designator)
    (lisp-pred designator-p ?designator)
    (lisp-fun designator-type ?designator ?type))

  (prolog:<- (obj-desig? ?designator)
    (bound ?designator)
    (lisp-pred designator-of-type-p ?designator :object))

  (prolog:<- (loc-desig? ?designator)
    (bound ?designator)
    (lisp-pred designator-of-type-p ?designator :location))

  (prolog:<- (action-desig? ?designator)
    (bound ?designator)
    (lisp-pred designator-of-type-p ?designator :action))

  (prolog:<- (motion-desig? ?designator)
    (bound ?designator)
    (lisp-pred designator-of-type-p ?designator :motion))

  (prolog:<- (desig-equal ?designator ?other)
    (bound ?designator)
    (bound ?other)
    (lisp-pred desig-equal ?designator ?other))

  (prolog:<- (current-designator ?designator ?current)
    (bound ?designator)
    (lisp-pred designator-p ?designator)
    (lisp-fun current-desig ?designator ?current))

  (prolog:<- (equated-designators ?designator ?equated)
    (bound ?designator)
    (lisp-pred designator-p ?designator)
    (lisp-fun equated-designators ?designator ?equated))

  (prolog:<- (desig-timestamp ?designator ?timestamp)
    (bound ?designator)
    (lisp-pred designator-p ?designator)
    (lisp-fun timestamp ?designator ?timestamp)
    (lisp-pred identity ?timestamp))

  (prolog:<- (effective-designator ?designator)
    (bound ?designator)
    (lisp-pred designator-p ?designator)
    (lisp-pred effective ?designator))

  (prolog:<- (desig-reference ?designator ?reference)
    (effective-designator ?designator)
    (lisp-fun designator-data ?designator ?reference)))
