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

;;; The predicates' names are exported so that fact groups and queries can
;;; name them with the desig: prefix too (Prolog matches them by name); as
;;; they name no Lisp function, their documentation is their function
;;; documentation.

(setf (documentation 'desig-prop 'function)
      "Prolog: (desig-prop ?designator (?key ?value)), a property of the designator."
      (documentation 'desig-class 'function)
      "Prolog: (desig-class ?designator ?type), the designator's type keyword (:action ...)."
      (documentation 'obj-desig? 'function)
      "Prolog: (obj-desig? ?designator), true for object designators."
      (documentation 'loc-desig? 'function)
      "Prolog: (loc-desig? ?designator), true for location designators."
      (documentation 'action-desig? 'function)
      "Prolog: (action-desig? ?designator), true for action designators."
      (documentation 'motion-desig? 'function)
      "Prolog: (motion-desig? ?designator), true for motion designators."
      (documentation 'current-designator 'function)
      "Prolog: (current-designator ?designator ?current), the youngest designator of its chain."
      (documentation 'desig-timestamp 'function)
      "Prolog: (desig-timestamp ?designator ?time), when the designator got its reference."
      (documentation 'effective-designator 'function)
      "Prolog: (effective-designator ?designator), true once it references something."
      (documentation 'desig-reference 'function)
      "Prolog: (desig-reference ?designator ?reference), what an effective designator references."
      (documentation 'action-grounding 'function)
      "Prolog, extendable: (action-grounding ?action-designator (?plan-function . ?arguments)),
the plan that performs the action designator; see action-designator.lisp."
      (documentation 'motion-grounding 'function)
      "Prolog, extendable: (motion-grounding ?motion-designator (?function . ?arguments)),
what carries out the motion designator; see motion-designator.lisp.")
