;;;; Tests of base poses from costmaps: reachable-for and visible-for poses stand free, at a sensible distance, facing the target.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun counter-target ()
  "A pose on the sink counter, where a cup would stand."
  (map-pose 1.5 0.3 0.9))

(defun robot-free-at-p (world pose)
  "True when the PR2 of WORLD, put at POSE, touches nothing but the floor."
  (let ((robot (btr:object world :pr2))
        (old (btr:pose (btr:object world :pr2))))
    (unwind-protect
         (progn (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:origin pose) (cl-tf:orientation pose)))
                (null (btr:robot-colliding-objects-without-attached
                       robot :allowed-collisions '((t t "floor")))))
      (setf (btr:pose robot) old))))

(defun faces-p (pose target)
  "True when POSE is turned about z towards TARGET's origin."
  (let ((from (cl-tf:origin pose)) (to (cl-tf:origin target)))
    (< (angle-difference (pose-yaw pose) (atan (- (cl-tf:y to) (cl-tf:y from))
                                               (- (cl-tf:x to) (cl-tf:x from))))
       1d-6)))

(defun check-base-poses (world poses target minimum maximum)
  "Check that each of POSES stands on the floor inside the kitchen, free of
collisions, between MINIMUM and MAXIMUM from TARGET, facing it."
  (dolist (pose poses)
    (let ((origin (cl-tf:origin pose)))
      (is (= 0d0 (cl-tf:z origin)))
      (is (< -2d0 (cl-tf:x origin) 1.85d0))
      ;; A sample lies anywhere in its cell, whose centre is in the ring.
      (is (<= (- minimum desig:*costmap-resolution*) (planar-distance pose target)
              (+ maximum desig:*costmap-resolution*)))
      (is (faces-p pose target))
      (is (robot-free-at-p world pose)))))

(test reachable-for-poses-are-free-near-the-target-and-face-it
  (with-kitchen-world (world :robot t)
    (let* ((?target (counter-target))
           (poses (first-solutions (desig:a location (reachable-for pr2)
                                            (location (desig:a location (pose ?target))))
                                   25)))
      (is (= 25 (length poses)))
      (check-base-poses world poses ?target 0.5d0 0.9d0))))

(test visible-for-poses-of-an-object-are-free-further-off-and-face-it
  (with-kitchen-world (world :robot t)
    (let* ((?object (desig:an object (type cup)))
           (target (counter-target))
           (poses (progn (desig:resolve-object-designator ?object :name :cup-1 :pose target)
                         (first-solutions (desig:a location (visible-for pr2) (object ?object)) 25))))
      (is (= 25 (length poses)))
      (check-base-poses world poses target 0.7d0 2d0)
      (is (some (lambda (pose) (> (planar-distance pose target) 1.2d0)) poses)))))

(test reachable-and-visible-together-take-both-rings
  (with-kitchen-world (world :robot t)
    (let* ((?target (counter-target))
           (poses (first-solutions (desig:a location (reachable-for pr2) (visible-for pr2)
                                            (location (desig:a location (pose ?target))))
                                   10)))
      (is (= 10 (length poses)))
      (check-base-poses world poses ?target 0.7d0 0.9d0))))

(test without-a-robot-poses-keep-the-footprint-radius-from-obstacles
  (with-kitchen-world (world)
    (let* ((?target (counter-target))
           (obstacles (desig:floor-obstacle-extents))
           (poses (first-solutions (desig:a location (reachable-for pr2)
                                            (location (desig:a location (pose ?target))))
                                   40)))
      (is (= 40 (length poses)))
      (dolist (pose poses)
        (let ((x (cl-tf:x (cl-tf:origin pose))) (y (cl-tf:y (cl-tf:origin pose))))
          ;; A pose lies in a cell whose centre keeps the radius; the cell is 5 cm.
          (is (notany (lambda (extent)
                        (destructuring-bind (min-x min-y min-z max-x max-y max-z) extent
                          (declare (ignore min-z max-z))
                          (let ((dx (max 0 (- min-x x) (- x max-x)))
                                (dy (max 0 (- min-y y) (- y max-y))))
                            (< (sqrt (+ (* dx dx) (* dy dy)))
                               (- desig:*robot-footprint-radius* desig:*costmap-resolution*)))))
                      obstacles)))))))

(test a-base-pose-location-without-a-target-is-a-designator-error
  (with-kitchen-world (world)
    (signals desig:designator-error (desig:reference (desig:a location (reachable-for pr2))))
    (signals desig:designator-error
      (desig:reference (desig:a location (visible-for pr2) (object (desig:an object (type cup))))))))

(test the-same-seed-gives-the-same-base-poses
  (with-kitchen-world (world :robot t)
    (flet ((base-poses (seed)
             (let ((*random-state* (sb-ext:seed-random-state seed))
                   (?target (counter-target)))
               (mapcar #'cl-tf:pose->list
                       (first-solutions (desig:a location (visible-for pr2)
                                                 (location (desig:a location (pose ?target))))
                                        10)))))
      (is (equal (base-poses 5) (base-poses 5)))
      (is (not (equal (base-poses 5) (base-poses 6)))))))
