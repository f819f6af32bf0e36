;;;; The pan-tilt unit process module: pointing the head camera at a pose, an object or a frame.

(in-package #:cram-xform.robot)

;;; The head pans about the torso's z and tilts about the pan link's y; the
;;; camera sits off both axes and looks along the tilt link's x.  The angles
;;; that put a point on the camera's optical axis follow from those offsets,
;;; which forward kinematics reads off the model: the pan makes the point's
;;; side offset in the pan link equal the camera's, the tilt makes its height
;;; in the tilt link equal the camera's.

(def-process-module ptu (move-head)
  "Carries out looking motions: turns the head so that the camera looks at the target.")

(defparameter *forward-gaze-point* (cl-tf:make-3d-vector 3d0 0d0 1.5d0)
  "The point, in the robot's base frame, the head looks at for (direction forward).")

(defun link-transforms (robot link-names)
  "The transforms from the map to ROBOT's links LINK-NAMES, from one forward kinematics."
  (let* ((model (pr2-kinematic-model))
         (poses (ffi:compute-link-poses model (robot-joint-positions robot)))
         (base (cl-tf:pose->transform (robot-base-pose robot))))
    (mapcar (lambda (name)
              (cl-tf:transform* base (cl-tf:pose->transform
                                      (pose-vector->pose poses (* 7 (ffi:kinematic-link-index model name))))))
            link-names)))

(defun relative-translation (from to)
  "The translation of the transform TO seen from the transform FROM."
  (cl-tf:translation (cl-tf:transform* (cl-tf:transform-inv from) to)))

(defun head-angles (robot point)
  "The head pan and tilt (two values) that make the btr ROBOT's camera look at
POINT (a 3d-vector in the map), or NIL when no angles within the joints'
limits do."
  (destructuring-bind (torso pan tilt camera)
      (link-transforms robot (list *arm-base-link* "head_pan_link" "head_tilt_link" *camera-frame*))
    (let* ((pan-origin (relative-translation torso pan))
           (tilt-origin (relative-translation pan tilt))
           (camera-offset (relative-translation tilt camera))
           (target (cl-tf:v- (cl-tf:transform-point (cl-tf:transform-inv torso) point) pan-origin))
           (side (+ (cl-tf:y tilt-origin) (cl-tf:y camera-offset)))
           (planar (sqrt (+ (expt (cl-tf:x target) 2) (expt (cl-tf:y target) 2)))))
      (when (> planar (abs side))
        (let* ((pan-angle (- (atan (cl-tf:y target) (cl-tf:x target)) (asin (/ side planar))))
               (ahead (- (+ (* (cos pan-angle) (cl-tf:x target)) (* (sin pan-angle) (cl-tf:y target)))
                         (cl-tf:x tilt-origin)))
               (up (- (cl-tf:z target) (cl-tf:z tilt-origin)))
               (distance (sqrt (+ (expt ahead 2) (expt up 2))))
               (height (cl-tf:z camera-offset)))
          (when (> distance (abs height))
            (let ((tilt-angle (- (asin (/ height distance)) (atan up ahead))))
              (multiple-value-bind (pan-lower pan-upper) (btr:joint-limits robot *head-pan-joint*)
                (multiple-value-bind (tilt-lower tilt-upper) (btr:joint-limits robot *head-tilt-joint*)
                  (when (and (<= pan-lower pan-angle pan-upper) (<= tilt-lower tilt-angle tilt-upper)
                             (> (- (* (cos tilt-angle) ahead) (* (sin tilt-angle) up))
                                (cl-tf:x camera-offset)))
                    (values pan-angle tilt-angle)))))))))))

(defun world-link-pose (name)
  "The pose of the link NAME of the projected robot or, failing that, of the
first URDF object of the world that has it; NIL when none has."
  (let ((robot (projected-robot)))
    (if (member name (btr:link-names robot) :test #'string=)
        (btr:link-pose robot name)
        (loop for object in (btr:objects (btr:world robot))
              when (and (typep object 'btr:robot-object)
                        (member name (btr:link-names object) :test #'string=))
                return (btr:link-pose object name)))))

(defun object-target-pose (object)
  "The pose in the map of OBJECT: an object designator (where it was
perceived, or the world object it names) or the name of a world object; NIL
when it has none."
  (if (typep object 'desig:object-designator)
      (let ((effective (desig:newest-effective-designator object)))
        (if (and effective (typep (desig:designator-data effective) 'desig:object-designator-data))
            (desig:object-pose (desig:designator-data effective))
            (let ((name (desig:object-designator-name object)))
              (and name (object-target-pose name)))))
      (let ((found (btr:object (btr:world (projected-robot)) object)))
        (and found (btr:pose found)))))

(defun looking-target-point (kind target)
  "The point in the map a looking motion's TARGET of KIND (:pose, :target,
:object, :frame or :direction) stands for, or NIL when it stands for none."
  (let ((robot (projected-robot)))
    (flet ((pose-point (pose)
             (and (typep pose 'cl-tf:pose) (cl-tf:origin (goal-in-map robot pose)))))
      (ecase kind
        (:pose (pose-point target))
        (:target (pose-point (if (typep target 'desig:location-designator)
                                 (desig:reference target)
                                 target)))
        (:object (pose-point (object-target-pose target)))
        (:frame (let ((pose (and (stringp target) (world-link-pose target))))
                  (and pose (cl-tf:origin pose))))
        (:direction (and (eq target :forward)
                         (cl-tf:transform-point (cl-tf:pose->transform (btr:pose robot))
                                                *forward-gaze-point*)))))))

(defun move-head (kind target)
  "Turn the projected robot's head so that its camera looks at TARGET, of
KIND (see `looking-target-point'); fail with looking-failure when TARGET names
no point, ptu-goal-unreachable when the head cannot turn to it."
  (let* ((robot (projected-robot))
         (point (looking-target-point kind target)))
    (unless point
      (motion-failed 'common-fail:looking-failure
                     :description (format nil "The looking target ~s ~a names no place" kind target)))
    (let ((target-pose (map-pose (cl-tf:make-pose point (cl-tf:make-identity-rotation)))))
      (multiple-value-bind (pan tilt) (head-angles robot point)
        (unless pan
          (motion-failed 'common-fail:ptu-goal-unreachable
                         :properties (list :target-pose target-pose)
                         :pose target-pose
                         :description (format nil "The head cannot turn to look at ~a" target-pose)))
        (let ((old-pan (btr:joint-state robot *head-pan-joint*))
              (old-tilt (btr:joint-state robot *head-tilt-joint*)))
          (btr:set-robot-state-from-joints (list (cons *head-pan-joint* pan)
                                                 (cons *head-tilt-joint* tilt))
                                           robot)
          (motion-done (head-motion-duration (- pan old-pan) (- tilt old-tilt))
                       :target-pose target-pose :pan pan :tilt tilt))))))
