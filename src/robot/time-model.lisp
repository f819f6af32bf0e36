;;;; The time model: how many projection seconds each kind of motion takes.

(in-package #:cram-xform.robot)

;;; Every motion takes a fixed setup time (planning, settling) plus the time
;;; its largest movement needs at the PR2's speeds.  The base is holonomic:
;;; it turns while it drives, so the slower of the two sets the time.  An arm
;;; moves its tool at a Cartesian speed but no joint faster than the joint
;;; speed, and the torso, when the motion moves it, is much slower than both.
;;; A motion found impossible before it moves (a goal in collision, no IK)
;;; costs only the check.

(defparameter *motion-setup-time* 0.1d0
  "The seconds every motion takes on top of its movement.")

(defparameter *failed-motion-time* 0.2d0
  "The seconds a motion takes that fails before anything moves.")

(defparameter *base-translation-speed* 0.5d0
  "The base's driving speed in m/s.")

(defparameter *base-rotation-speed* 0.8d0
  "The base's turning speed in rad/s.")

(defparameter *tool-speed* 0.25d0
  "The speed of an arm's tool frame in m/s.")

(defparameter *arm-joint-speed* 1.0d0
  "The speed of an arm joint in rad/s.")

(defparameter *torso-speed* 0.013d0
  "The torso's lifting speed in m/s (its URDF velocity limit).")

(defparameter *head-speed* 1.5d0
  "The speed of the head's pan and tilt joints in rad/s.")

(defparameter *gripper-time* 0.6d0
  "The seconds a gripper takes to open or close.")

(defparameter *perception-time* 0.5d0
  "The seconds one detection takes: taking the image and recognising objects.")

(defun yaw-difference (pose other)
  "The absolute angle (rad) about z between the orientations of POSE and OTHER."
  (flet ((yaw (pose)
           (let ((q (cl-tf:orientation pose)))
             (atan (* 2 (+ (* (cl-tf:w q) (cl-tf:z q)) (* (cl-tf:x q) (cl-tf:y q))))
                   (- 1 (* 2 (+ (expt (cl-tf:y q) 2) (expt (cl-tf:z q) 2))))))))
    (abs (- (mod (+ (- (yaw pose) (yaw other)) pi) (* 2 pi)) pi))))

(defun planar-distance (pose other)
  "The distance between the origins of POSE and OTHER in the floor's plane."
  (let ((a (cl-tf:origin pose))
        (b (cl-tf:origin other)))
    (sqrt (+ (expt (- (cl-tf:x a) (cl-tf:x b)) 2) (expt (- (cl-tf:y a) (cl-tf:y b)) 2)))))

(defun base-motion-duration (from to)
  "The seconds the base takes to drive from the pose FROM to the pose TO."
  (+ *motion-setup-time*
     (max (/ (planar-distance from to) *base-translation-speed*)
          (/ (yaw-difference from to) *base-rotation-speed*))))

(defun torso-motion-duration (from to)
  "The seconds the torso takes from the height FROM to the height TO."
  (+ *motion-setup-time* (/ (abs (- to from)) *torso-speed*)))

(defun continuous-joint-p (name)
  "True when the PR2's joint NAME turns without limits, so that its values
2 pi apart are the same position."
  (let* ((model (pr2-kinematic-model))
         (index (ffi:kinematic-variable-index model name :errorp nil)))
    (and index (= 1 (sbit (ffi:kinematic-model-continuous model) index)))))

(defun joint-distance (from to)
  "The largest change of a joint between the alists (joint-name . value) FROM
and TO (the joints of TO; a joint FROM lacks does not count), continuous
joints the short way round."
  (or (loop for (name . value) in to
            for old = (cdr (assoc name from :test #'string=))
            when old
              maximize (let ((change (abs (- value old))))
                         (if (continuous-joint-p name)
                             (let ((wrapped (mod change (* 2 pi))))
                               (min wrapped (- (* 2 pi) wrapped)))
                             change)))
      0d0))

(defun arm-motion-duration (tool-distance joint-distance &optional (torso-travel 0d0))
  "The seconds an arm motion takes whose tool moves TOOL-DISTANCE metres and
whose joints move at most JOINT-DISTANCE radians, the torso TORSO-TRAVEL metres."
  (+ *motion-setup-time*
     (max (/ tool-distance *tool-speed*)
          (/ joint-distance *arm-joint-speed*)
          (/ torso-travel *torso-speed*))))

(defun head-motion-duration (pan-change tilt-change)
  "The seconds the head takes to turn by PAN-CHANGE and TILT-CHANGE radians."
  (+ *motion-setup-time* (/ (max (abs pan-change) (abs tilt-change)) *head-speed*)))

(defun gripper-motion-duration ()
  "The seconds a gripper takes to open or close."
  (+ *motion-setup-time* *gripper-time*))

(defun perception-duration ()
  "The seconds one detection takes."
  (+ *motion-setup-time* *perception-time*))
