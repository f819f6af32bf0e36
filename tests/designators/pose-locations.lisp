;;;; Tests of the (pose ?pose) and (obj ?object) locations.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(test a-pose-location-references-its-pose-and-has-no-other
  (let* ((pose (map-pose 1 1 1))
         (location (let ((?pose pose)) (desig:a location (pose ?pose)))))
    (is (eq pose (desig:reference location)))
    (is (null (desig:next-solution location)))))

(test a-pose-that-is-no-pose-is-a-designator-error
  (signals desig:designator-error (desig:reference (desig:a location (pose (list 1 2 3))))))

(test an-object-location-is-where-its-object-was-seen
  (let* ((?object (desig:an object (type cup)))
         (location (desig:a location (obj ?object))))
    (desig:resolve-object-designator ?object :name :cup-1 :pose (map-pose 1.5 0.2 0.9))
    (is (= 1.5d0 (cl-tf:x (cl-tf:origin (desig:reference location)))))))

(test an-object-location-of-an-unseen-object-is-where-the-world-has-it
  (with-kitchen-world (world)
    (add-box world :cup-1 1.4 0.3 0.95)
    (let* ((?object (desig:an object (type cup) (name cup-1)))
           (pose (desig:reference (desig:a location (obj ?object)))))
      (is (typep pose 'cl-tf:pose-stamped))
      (is (string= "map" (cl-tf:frame-id pose)))
      (is (< (abs (- 0.3d0 (cl-tf:y (cl-tf:origin pose)))) 1d-6)))
    (is (< (abs (- 1.4d0 (cl-tf:x (cl-tf:origin (desig:reference (desig:a location (obj :cup-1))))))) 1d-6))))

(test an-object-location-of-an-unknown-object-is-a-designator-error
  (with-kitchen-world (world)
    (signals desig:designator-error
      (desig:reference (desig:a location (obj (desig:an object (type cup))))))))
