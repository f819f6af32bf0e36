;;;; Tests of src/robot/grasps.lisp: grasp poses that fit the objects and the gripper.

(in-package #:cram-xform.robot.tests)

(def-suite grasps :in robot :description "Grasping knowledge per object type.")

(in-suite grasps)

(defun tool-axis (pose axis)
  "The map direction of the tool frame's AXIS (0 x, 1 y, 2 z) at POSE."
  (cl-tf:rotate (cl-tf:orientation pose)
                (case axis
                  (0 (cl-tf:make-3d-vector 1 0 0))
                  (1 (cl-tf:make-3d-vector 0 1 0))
                  (t (cl-tf:make-3d-vector 0 0 1)))))

(test the-thesis-grasps-are-there
  (is (subsetp '(:front :top) (cram-xform.robot:object-type-grasps :cup)))
  (is (member :front (cram-xform.robot:object-type-grasps :milk)))
  (is (member :front (cram-xform.robot:object-type-grasps :breakfast-cereal)))
  (is (equal '(:top) (cram-xform.robot:object-type-grasps :spoon)))
  (is (equal '(:rim) (cram-xform.robot:object-type-grasps :bowl)))
  (is (equal '(:rim) (cram-xform.robot:object-type-grasps :tray)))
  (is (null (cram-xform.robot:object-type-grasps :tray-base))))

(test grasps-point-the-tool-along-the-approach-and-close-across-the-object
  (dolist (type cram-xform.robot:*object-types*)
    (dolist (name (cram-xform.robot:object-type-grasps type))
      (let* ((grasp (cram-xform.robot:find-grasp type name))
             (pose (cram-xform.robot:grasp-pose type name)))
        (is (cl-tf:v= (cram-xform.robot:grasp-approach grasp) (tool-axis pose 0) 1d-9))
        (is (cl-tf:v= (cram-xform.robot:grasp-closing grasp) (tool-axis pose 1) 1d-9))
        ;; The gripper opens 0.09 m at most; the object must fit, and its width
        ;; across the fingers (from its bounds) is what the gripper holds.
        (is (<= (cram-xform.robot:grasp-holding-opening grasp) cram-xform.robot:*gripper-open-position*))
        (multiple-value-bind (minimum maximum) (cram-xform.robot:object-type-bounds type)
          (let ((closing (vector-numbers (cram-xform.robot:grasp-closing grasp)))
                ;; The finger tips reach 0.028 m past the tool frame.
                (tips (vector-numbers (cl-tf:v+ (cram-xform.robot:grasp-position grasp)
                                                (cl-tf:v* (cram-xform.robot:grasp-approach grasp)
                                                          0.028d0)))))
            (is (every (lambda (low value high) (<= (- low 1d-9) value (+ high 1d-9)))
                       minimum tips maximum)
                "The ~s grasp of ~s puts the finger tips outside the object" name type)
            (unless (eq type :bowl)
              (is (< (abs (- (cram-xform.robot:grasp-holding-opening grasp)
                             (reduce #'+ (mapcar (lambda (low high axis) (* (abs axis) (- high low)))
                                                 minimum maximum closing))))
                     1d-9)
                  "The ~s grasp of ~s does not hold the object's width" name type))))))))

(test pre-grasp-and-lift-poses
  (let* ((object (cram-xform.robot:standing-pose :milk 0.85d0 1.4d0 0.5d0 :yaw pi))
         (poses (cram-xform.robot:grasp-poses :milk :front object)))
    (destructuring-bind (pre grasp lift) poses
      ;; The milk turned by pi: its front grasp approaches along the map's -x,
      ;; so the pre-grasp pose is 0.1 m further along +x.
      (is (close-to-p '(1.4d0 0.5d0 0.97d0) (vector-numbers (cl-tf:origin grasp)) 1d-9))
      (is (close-to-p '(1.5d0 0.5d0 0.97d0) (vector-numbers (cl-tf:origin pre)) 1d-9))
      (is (close-to-p '(1.4d0 0.5d0 1.07d0) (vector-numbers (cl-tf:origin lift)) 1d-9))
      (is (cl-tf:v= (cl-tf:make-3d-vector -1 0 0) (tool-axis grasp 0) 1d-9)))))

(test the-tray-holds-three-objects-clear-of-its-rim-grasp
  (let ((boxes (loop for type in '(:breakfast-cereal :milk :cup)
                     for index from 0
                     collect (let ((pose (cram-xform.robot:tray-slot-pose index type))
                                   (size (cram-xform.robot:object-type-dimensions type)))
                               ;; Turned by pi/2: x extent is the object's y size.
                               (list (- (cl-tf:x (cl-tf:origin pose)) (/ (cl-tf:y size) 2))
                                     (+ (cl-tf:x (cl-tf:origin pose)) (/ (cl-tf:y size) 2))
                                     (/ (cl-tf:x size) 2)
                                     (- (cl-tf:z (cl-tf:origin pose))
                                        (cram-xform.robot:object-type-bottom-height type)))))))
    (loop for ((low-a high-a) (low-b)) on boxes
          while low-b
          do (is (< high-a low-b)))
    (dolist (box boxes)
      (destructuring-bind (low high half-width bottom) box
        (is (< -0.215d0 low high 0.215d0))
        (is (< half-width 0.145d0))
        (is (< (abs (- bottom -0.005d0)) 1d-9))))
    ;; The rim grasp's finger pads reach 0.028 m past the tool frame: short of the first object.
    (is (< (+ (cl-tf:x (cram-xform.robot:grasp-position (cram-xform.robot:find-grasp :tray :rim)))
              0.028d0)
           (first (first boxes))))))

(test the-side-grasp-is-the-front-one
  (is (eq (cram-xform.robot:find-grasp :milk :front) (cram-xform.robot:find-grasp :milk :side))))

(test unknown-grasps-are-named
  (signals error (cram-xform.robot:find-grasp :spoon :front))
  (signals error (cram-xform.robot:tray-slot-pose 3 :cup)))
