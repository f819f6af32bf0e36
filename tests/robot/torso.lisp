;;;; Tests of src/robot/torso.lisp: lifting the torso within its range.

(in-package #:cram-xform.robot.tests)

(def-suite torso :in robot :description "The torso process module.")

(in-suite torso)

(test the-torso-moves-within-its-range-and-not-beyond
  (with-projection (world)
    (let ((camera-height (cl-tf:z (cl-tf:origin (btr:link-pose robot:*projected-robot* robot:*camera-frame*)))))
      (exe:perform (desig:a motion (type moving-torso) (joint-angle 0.2d0)))
      (is (< (abs (- 0.2d0 (btr:joint-state robot:*projected-robot* robot:*torso-joint*))) 1d-6))
      (is (< (abs (- (+ camera-height 0.2d0)
                     (cl-tf:z (cl-tf:origin (btr:link-pose robot:*projected-robot* robot:*camera-frame*)))))
             1d-6))
      (signals common-fail:manipulation-goal-not-reached
        (exe:perform (desig:a motion (type moving-torso) (joint-angle 0.5d0))))
      (is (< (abs (- 0.2d0 (btr:joint-state robot:*projected-robot* robot:*torso-joint*))) 1d-6))
      (let ((records (robot:task-tree-motion-records (current-tree) :type :moving-torso)))
        (is (equal '(t nil) (mapcar #'robot:motion-record-succeeded-p records)))
        (is (equal '(0.2d0 0.5d0) (mapcar (lambda (record) (robot:motion-record-property record :torso-goal))
                                          records)))))))

(test a-torso-that-would-lift-a-held-object-into-a-shelf-stays
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0))
    (let* ((robot robot:*projected-robot*)
           (tool (cl-tf:origin (robot:tool-frame-pose robot :right)))
           (box (btr:add-object world :box 'held-box (cl-tf:make-pose tool (cl-tf:make-identity-rotation))
                                :size '(0.05d0 0.05d0 0.05d0) :mass 0.2d0)))
      (robot:hold-object robot :right box)
      ;; A board 10 cm above the held box, out of the robot's own way.
      (btr:add-object world :box 'board (cl-tf:make-pose (cl-tf:v+ tool (cl-tf:make-3d-vector 0d0 0d0 0.1d0))
                                                         (cl-tf:make-identity-rotation))
                      :size '(0.1d0 0.1d0 0.02d0))
      (is (null (robot:robot-world-collisions robot)))
      (signals common-fail:manipulation-goal-not-reached
        (exe:perform (desig:a motion (type moving-torso) (joint-angle 0.1d0))))
      (is (= 0d0 (btr:joint-state robot robot:*torso-joint*))))))
