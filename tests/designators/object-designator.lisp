;;;; Tests of object designators: resolution by perception, and the object's timestamped poses.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun map-pose (x y z &optional (stamp 0))
  "The pose-stamped at X Y Z in the map, not turned, stamped STAMP."
  (cl-tf:make-pose-stamped "map" stamp (cl-tf:make-3d-vector x y z) (cl-tf:make-identity-rotation)))

(test an-unresolved-object-designator-references-nothing
  (let ((designator (desig:an object (type cup))))
    (signals desig:designator-error (desig:reference designator))
    (is (null (desig:next-solution designator)))
    (is (null (desig:object-designator-name designator)))))

(test resolving-an-object-designator-equates-an-effective-one-with-the-object
  (let* ((designator (desig:an object (type cup)))
         (resolved (desig:resolve-object-designator designator :name :cup-1
                                                               :pose (map-pose 1 2 0.9 3)
                                                               :timestamp 3d0)))
    (is (eq resolved (desig:current-desig designator)))
    (is (desig:effective resolved))
    (is (= 3d0 (desig:timestamp resolved)))
    (is (eq :cup-1 (desig:desig-prop-value resolved :name)))
    (is (eq :cup (desig:desig-prop-value resolved :type)))
    (let ((data (desig:reference designator)))
      (is (eq data (desig:reference resolved)))
      (is (eq :cup-1 (desig:object-identifier data)))
      (is (eq :cup (desig:object-type data)))
      (is (= 2d0 (cl-tf:y (cl-tf:origin (desig:object-pose data))))))
    (is (eq :cup-1 (desig:object-designator-name designator)))
    (is (eq resolved (desig:next-solution designator)))))

(test the-chain-answers-where-the-object-was-at-a-time
  (let ((designator (desig:an object (type milk))))
    (desig:resolve-object-designator designator :name :milk-1 :pose (map-pose 1 0 0.9) :timestamp 2d0)
    (desig:resolve-object-designator designator :name :milk-1 :pose (map-pose 0 1 0.8d0) :timestamp 5d0)
    (is (equal '(2d0 5d0) (mapcar #'car (desig:designator-pose-history designator))))
    (is (null (desig:object-pose-at designator 1d0)))
    (is (= 1d0 (cl-tf:x (cl-tf:origin (desig:object-pose-at designator 2d0)))))
    (is (= 1d0 (cl-tf:x (cl-tf:origin (desig:object-pose-at designator 4.9d0)))))
    (is (= 1d0 (cl-tf:y (cl-tf:origin (desig:object-pose-at designator 5d0)))))
    (is (= 1d0 (cl-tf:y (cl-tf:origin (desig:object-pose-at designator 100d0)))))
    (is (= 0.8d0 (cl-tf:z (cl-tf:origin (desig:object-pose (desig:reference designator))))))))

(test an-older-resolved-designator-keeps-its-own-pose
  (let* ((designator (desig:an object (type cup)))
         (seen (desig:resolve-object-designator designator :name :cup-1 :pose (map-pose 1 0 0)
                                                           :timestamp 1d0)))
    (desig:resolve-object-designator designator :name :cup-1 :pose (map-pose 2 0 0) :timestamp 2d0)
    (is (= 1d0 (cl-tf:x (cl-tf:origin (desig:object-pose (desig:reference seen))))))
    (is (= 2d0 (cl-tf:x (cl-tf:origin (desig:object-pose (desig:reference designator))))))))

(test resolution-is-stamped-with-the-projection-clock-by-default
  (let ((cpl:*projection-clock* (constantly 12.5d0))
        (designator (desig:an object (type cup))))
    (is (= 12.5d0 (desig:timestamp (desig:resolve-object-designator designator :name :cup-1
                                                                               :pose (map-pose 0 0 0)))))))
