;;;; Tests of the labels designators and poses get in task tree pictures and outlines.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(test action-labels-say-the-type-and-the-object
  (is (string= "transporting cup"
               (cpl:parameter-label (desig:an action (type transporting)
                                              (object (desig:an object (type cup)))
                                              (target (desig:a location (on "CounterTop")))))))
  (is (string= "fetching milk"
               (cpl:parameter-label (desig:an action (type fetching)
                                              (object (desig:an object (type milk)))))))
  (is (string= "navigating"
               (cpl:parameter-label (desig:an action (type navigating)
                                              (location (desig:a location (pose nil)))))))
  (is (string= "breakfast-cereal"
               (cpl:parameter-label (desig:an object (type breakfast-cereal))))))

(test other-designators-and-poses-get-short-labels
  (is (string= "navigating" (cpl:parameter-label (desig:a motion (type navigating)))))
  (is (string= "location on CounterTop" (cpl:parameter-label (desig:a location (on "CounterTop")))))
  (is (string= "location reachable-for pr2"
               (cpl:parameter-label (desig:a location (reachable-for pr2) (object :cup-1)))))
  (is (string= "pose (1.00 2.00 0.85)" (cpl:parameter-label (map-pose 1 2 0.85d0)))))
