;;;; Tests of the a, an and all macros: which parts of a designator are evaluated and how.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defvar *special-target* :the-special-target
  "A special variable a designator property names.")

(defun target-name (suffix)
  "A keyword made of TARGET- and SUFFIX."
  (intern (format nil "TARGET-~a" suffix) :keyword))

(test plain-symbols-become-keywords-and-variables-are-evaluated
  (let* ((?object (desig:an object (type cup)))
         (designator (desig:an action (type fetching) (object ?object))))
    (is (typep designator 'desig:action-designator))
    (is (equal `((:type :fetching) (:object ,?object)) (desig:properties designator)))
    (is (eq :an (desig:quantifier designator)))
    (is (eq :a (desig:quantifier (desig:a location (pose ?object)))))))

(test strings-numbers-and-keywords-stay-and-specials-are-evaluated
  (let ((designator (desig:a location (on "CounterTop") (height 0.85) (side :left)
                             (target *special-target*) (flag t) (nothing nil))))
    (is (equal '((:on "CounterTop") (:height 0.85) (:side :left)
                 (:target :the-special-target) (:flag t) (:nothing nil))
               (desig:properties designator)))))

(test nested-designators-are-made-whatever-package-their-quantifier-is-in
  (let* ((?type :milk)
         (designator (desig:an action (type transporting)
                               (object (an object (type ?type)))
                               (location (desig:a location (on "CounterTop"))))))
    (let ((object (desig:desig-prop-value designator :object))
          (location (desig:desig-prop-value designator :location)))
      (is (typep object 'desig:object-designator))
      (is (eq :milk (desig:desig-prop-value object :type)))
      (is (typep location 'desig:location-designator))
      (is (equal "CounterTop" (desig:desig-prop-value location :on))))))

(test lisp-forms-are-evaluated-and-keyword-lists-are-data
  (let ((designator (desig:a location
                             (pose (cl-tf:make-pose-stamped "map" 0.0 (cl-tf:make-3d-vector 1 1 1)
                                                            (cl-tf:make-quaternion 0 0 0 1)))
                             (names (target-name "A"))
                             (arms (:left right)))))
    (is (typep (desig:desig-prop-value designator :pose) 'cl-tf:pose-stamped))
    (is (= 1d0 (cl-tf:x (cl-tf:origin (desig:desig-prop-value designator :pose)))))
    (is (eq :target-a (desig:desig-prop-value designator :names)))
    (is (equal '(:left :right) (desig:desig-prop-value designator :arms)))))

(test properties-may-have-several-values-and-when-adds-them-conditionally
  (let* ((?arm :left)
         (?grasp nil)
         (designator (desig:an action (type reaching) (goal 1 2 3)
                               (when ?arm (arm ?arm))
                               (when ?grasp (grasp ?grasp)))))
    (is (equal '((:type :reaching) (:goal 1 2 3) (:arm :left)) (desig:properties designator)))))

(test all-makes-designators-of-the-singular-type
  (let ((designator (desig:all objects (type cup))))
    (is (typep designator 'desig:object-designator))
    (is (eq :all (desig:quantifier designator)))))

(test a-malformed-property-is-refused-when-the-macro-expands
  (signals error (macroexpand-1 '(desig:a location on-counter)))
  (signals error (macroexpand-1 '(desig:a location ("on" "CounterTop")))))
