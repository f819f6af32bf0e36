;;;; Tests of src/plans/action-groundings.lisp: each action type grounds to its plan function and arguments.

(in-package #:cram-xform.plans.tests)

(def-suite action-groundings :in plans :description "Action designators grounded to plans.")

(in-suite action-groundings)

(test every-action-type-grounds-to-its-plan-with-its-properties
  (let ((?object (desig:an object (type cup)))
        (?location (desig:a location (on "CounterTop")))
        (?target (desig:a location (on "CounterTop")))
        (?container (desig:an object (type fridge))))
    (flet ((grounding (designator) (desig:reference designator)))
      (is-true (equal (list 'pp-plans:navigate ?location)
                 (grounding (desig:an action (type navigating) (location ?location)))))
      (is-true (equal (list 'pp-plans:look :object ?object)
                 (grounding (desig:an action (type looking) (object ?object)))))
      (is-true (equal (list 'pp-plans:detect ?object)
                 (grounding (desig:an action (type detecting) (object ?object)))))
      (is-true (equal (list 'pp-plans:search-for-object ?object ?location)
                 (grounding (desig:an action (type searching) (object ?object) (location ?location)))))
      (is (equal (list 'pp-plans:park-arms nil) (grounding (desig:an action (type parking-arms)))))
      (is (equal (list 'pp-plans:park-arms '(:left))
                 (grounding (desig:an action (type parking-arms) (arms (:left))))))
      (is-true (equal (list 'pp-plans:pick-up ?object :left :top)
                 (grounding (desig:an action (type picking-up) (object ?object) (arm left) (grasp top)))))
      (is-true (equal (list 'pp-plans:place ?object ?target nil)
                 (grounding (desig:an action (type placing) (object ?object) (target ?target)))))
      (is-true (equal (list 'pp-plans:fetch ?object ?location :right nil)
                 (grounding (desig:an action (type fetching) (object ?object) (location ?location)
                                      (arm right)))))
      (is-true (equal (list 'pp-plans:deliver ?object ?target nil)
                 (grounding (desig:an action (type delivering) (object ?object) (target ?target)))))
      (is-true (equal (list 'pp-plans:transport ?object ?location ?target nil)
                 (grounding (desig:an action (type transporting) (object ?object) (location ?location)
                                      (target ?target)))))
      (is-true (equal (list 'pp-plans:access-container ?container)
                 (grounding (desig:an action (type accessing-container) (container ?container)))))
      (is-true (equal (list 'pp-plans:close-container ?container)
                 (grounding (desig:an action (type closing-container) (container ?container)))))
      (is-true (equal (list 'pp-plans:transport-from-container ?object ?location ?target ?container nil)
                 (grounding (desig:an action (type transporting-from-container) (object ?object)
                                      (location ?location) (target ?target) (container ?container))))))))

(test an-action-missing-a-property-it-needs-has-no-grounding
  (signals desig:designator-error
    (desig:reference (desig:an action (type fetching) (object (desig:an object (type cup)))))))
