;;;; Tests of the Prolog predicates about designators.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun query-values (variable query)
  "The values of VARIABLE in every solution of the Prolog QUERY."
  (mapcar (lambda (bindings) (cut:var-value variable bindings)) (cut:force-ll (prolog:prolog query))))

(test desig-prop-finds-properties-of-a-designator
  (let ((designator (desig:an action (type fetching) (object :cup-1) (arm :left))))
    (is (equal '(:fetching) (query-values '?type `(desig:desig-prop ,designator (:type ?type)))))
    (is (equal '(:type :object :arm)
               (query-values '?key `(desig:desig-prop ,designator (?key ?_)))))
    (is (null (prolog:prolog `(desig:desig-prop ,designator (:type :delivering)))))
    (is (null (prolog:prolog `(desig:desig-prop :not-a-designator (:type ?type)))))))

(test kind-predicates-tell-designators-apart
  (let ((action (desig:an action (type fetching)))
        (location (desig:a location (on "CounterTop")))
        (object (desig:an object (type cup)))
        (motion (desig:a motion (type looking))))
    (is (prolog:prolog `(desig:action-desig? ,action)))
    (is (null (prolog:prolog `(desig:action-desig? ,location))))
    (is (prolog:prolog `(desig:loc-desig? ,location)))
    (is (prolog:prolog `(desig:obj-desig? ,object)))
    (is (prolog:prolog `(desig:motion-desig? ,motion)))
    (is (equal '(:location) (query-values '?class `(desig:desig-class ,location ?class))))))

(test chain-predicates-follow-equated-designators
  (let* ((object (desig:an object (type cup)))
         (resolved (desig:resolve-object-designator object :name :cup-1 :pose (map-pose 0 0 0)
                                                           :timestamp 7d0)))
    (is (equal (list resolved) (query-values '?current `(desig:current-designator ,object ?current))))
    (is (prolog:prolog `(desig:desig-equal ,object ,resolved)))
    (is (null (prolog:prolog `(desig:desig-equal ,object ,(desig:an object (type cup))))))
    (is (equal '(7d0) (query-values '?time `(desig:desig-timestamp ,resolved ?time))))
    (is (null (prolog:prolog `(desig:desig-timestamp ,object ?time))))
    (is (prolog:prolog `(desig:effective-designator ,resolved)))
    (is (equal (list (desig:designator-data resolved))
               (query-values '?data `(desig:desig-reference ,resolved ?data))))))
