;;;; Fixtures of the designator tests: worlds with the kitchen, the PR2 and objects, and a fresh registry of location resolvers.

(in-package #:cram-xform.designators.tests)

(defvar *kitchen-description* nil
  "The kitchen's URDF description, loaded once.")

(defvar *pr2-description* nil
  "The PR2's URDF description, loaded once.")

(defun kitchen-description ()
  "The kitchen's URDF description."
  (or *kitchen-description*
      (setf *kitchen-description* (ffi:load-urdf (project-file "urdf/kitchen.urdf")))))

(defun pr2-description ()
  "The PR2's URDF description."
  (or *pr2-description*
      (setf *pr2-description* (ffi:load-urdf (project-file "urdf/pr2.urdf")))))

(defparameter *parked-arms*
  '(("l_shoulder_pan_joint" . 1.712d0) ("l_shoulder_lift_joint" . -0.264d0)
    ("l_upper_arm_roll_joint" . 1.38d0) ("l_elbow_flex_joint" . -2.12d0)
    ("l_forearm_roll_joint" . 16.996d0) ("l_wrist_flex_joint" . -0.073d0)
    ("l_wrist_roll_joint" . 0d0)
    ("r_shoulder_pan_joint" . -1.712d0) ("r_shoulder_lift_joint" . -0.256d0)
    ("r_upper_arm_roll_joint" . -1.463d0) ("r_elbow_flex_joint" . -2.12d0)
    ("r_forearm_roll_joint" . 1.766d0) ("r_wrist_flex_joint" . -0.07d0)
    ("r_wrist_roll_joint" . 0.051d0))
  "The PR2's parked arms (the robot and kitchen facts), so that the base is
what touches the kitchen first.")

(defun call-with-kitchen-world (function robot)
  "Call FUNCTION in a new current world holding the kitchen (:kitchen) and,
with ROBOT, the PR2 (:pr2) at the origin with its arms parked, with the
random state seeded the same each time, so that each test samples the same."
  (btr:with-new-world (world)
    (btr:add-object world :urdf :kitchen nil :urdf (kitchen-description))
    (when robot
      (btr:add-object world :urdf :pr2 nil :urdf (pr2-description) :joint-states *parked-arms*))
    (let ((*random-state* (sb-ext:seed-random-state 1)))
      (funcall function world))))

(defmacro with-kitchen-world ((world &key robot) &body body)
  "Run BODY with WORLD bound to a new current world holding the kitchen and,
with ROBOT, the PR2 at the origin, arms parked."
  `(call-with-kitchen-world (lambda (,world) (declare (ignorable ,world)) ,@body) ,robot))

(defun add-box (world name x y z &key (size '(0.08 0.08 0.2)))
  "Add a static box item NAME of SIZE to WORLD, its centre at X Y Z."
  (btr:add-object world :box name (list (list x y z) '(0 0 0 1)) :size size :types '(:box)))

(defmacro with-location-resolvers ((&key (keep t)) &body body)
  "Run BODY with the registries of location generators and validators bound
to copies (of the registered ones when KEEP, else empty), so that what BODY
registers is gone after."
  `(let ((desig::*location-generators* (if ,keep desig::*location-generators* '()))
         (desig::*location-validators* (if ,keep desig::*location-validators* '())))
     ,@body))

(defun planar-distance (pose other)
  "The distance between the origins of the poses POSE and OTHER in the floor's plane."
  (let ((a (cl-tf:origin pose)) (b (cl-tf:origin other)))
    (sqrt (+ (expt (- (cl-tf:x a) (cl-tf:x b)) 2) (expt (- (cl-tf:y a) (cl-tf:y b)) 2)))))

(defun pose-yaw (pose)
  "The rotation of POSE about z."
  (let ((q (cl-tf:orientation pose)))
    (atan (* 2 (+ (* (cl-tf:w q) (cl-tf:z q)) (* (cl-tf:x q) (cl-tf:y q))))
          (- 1 (* 2 (+ (expt (cl-tf:y q) 2) (expt (cl-tf:z q) 2)))))))

(defun angle-difference (angle other)
  "The absolute difference of the angles ANGLE and OTHER, in [0, pi]."
  (abs (- (mod (+ (- angle other) pi) (* 2 pi)) pi)))
