;;;; Tests of src/robot/ptu.lisp: pointing the head camera at poses, objects and frames.

(in-package #:cram-xform.robot.tests)

(def-suite ptu :in robot :description "The pan-tilt unit process module.")

(in-suite ptu)

(defun segmentation-centroid (world camera object)
  "The mean column and row (two values) of OBJECT's pixels in CAMERA's segmentation of WORLD."
  (let* ((image (btr:render-camera-view world camera :outputs '(:segmentation)))
         (width (btr:camera-image-width image))
         (ids (btr:camera-image-segmentation image))
         (count 0) (columns 0) (rows 0))
    (dotimes (index (length ids))
      (when (= (aref ids index) (btr:object-id object))
        (incf count)
        (multiple-value-bind (row column) (floor index width)
          (incf rows row)
          (incf columns column))))
    (if (zerop count)
        (values nil nil)
        (values (/ columns count 1d0) (/ rows count 1d0)))))

(test looking-at-a-pose-puts-it-on-the-camera-axis
  (with-projection (world :robot-pose (base-pose 0.6d0 0.4d0 0.3d0))
    (dolist (point '((1.4d0 0.45d0 0.9d0) (1.5d0 -0.6d0 0.5d0) (-1d0 1.7d0 0.9d0) (1.9d0 0.4d0 1.8d0)))
      (let ((pose (cl-tf:make-pose (apply #'cl-tf:make-3d-vector point) (cl-tf:make-identity-rotation))))
        (look-at pose)
        (is (< (camera-angle-to (cl-tf:origin pose)) 1d-6) "The camera misses ~s" point)))))

(test a-looked-at-cup-is-in-the-image-centre
  (with-projection (world :robot-pose (base-pose 0.6d0 0.7d0))
    (let* ((cup (robot:spawn-object :cup :cup (counter-pose :cup 1.4d0 0.3d0)))
           (?cup (desig:an object (type cup) (name cup))))
      (exe:perform (desig:a motion (type looking) (object ?cup)))
      (let ((camera (robot:robot-camera robot:*projected-robot* :width 160 :height 120)))
        (multiple-value-bind (column row) (segmentation-centroid world camera cup)
          (is (< (abs (- column 79.5d0)) 3d0))
          (is (< (abs (- row 59.5d0)) 3d0)))))))

(test looking-at-frames-and-forward
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0 (/ pi 2)))
    (exe:perform (desig:a motion (type looking) (frame "iai_fridge_door")))
    (is (< (camera-angle-to (cl-tf:origin (btr:link-pose (btr:find-object robot:*kitchen-name*)
                                                         "iai_fridge_door")))
           1d-6))
    (exe:perform (desig:a motion (type looking) (frame "r_gripper_tool_frame")))
    (is (< (camera-angle-to (cl-tf:origin (robot:tool-frame-pose robot:*projected-robot* :right))) 1d-6))
    (exe:perform (desig:a motion (type looking) (direction forward)))
    (is (< (camera-angle-to (cl-tf:make-3d-vector 0.3d0 3.5d0 1.5d0)) 1d-6))))

(test the-head-cannot-look-straight-up-or-at-nothing
  (with-projection (world)
    (let ((above (cl-tf:make-pose (cl-tf:make-3d-vector 0.35d0 0.5d0 3d0) (cl-tf:make-identity-rotation))))
      (signals common-fail:ptu-goal-unreachable (look-at above))
      (signals common-fail:looking-failure
        (exe:perform (desig:a motion (type looking) (frame "no_such_link"))))
      (signals common-fail:looking-failure
        (exe:perform (desig:a motion (type looking) (object no-such-object))))
      (is (= 0d0 (btr:joint-state robot:*projected-robot* robot:*head-pan-joint*))))))
