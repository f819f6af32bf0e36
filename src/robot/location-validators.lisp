;;;; The location validators of base poses: reachable-for by IK from the candidate pose, visible-for by rendering from it.

(in-package #:cram-xform.robot)

;;; The designators layer samples base poses for (reachable-for pr2) and
;;; (visible-for pr2) locations around their target, a (location ...) or an
;;; (object ...), and rejects those where the robot collides.  These
;;; validators put the world's robot at each remaining candidate, check, and
;;; put it back:
;;; - reachable-for: some arm reaches the target, without collisions, the
;;;   torso free to move.  An object target (or a location with an object to
;;;   put there) is reached at one of its type's grasps, an arm holding the
;;;   object or else the free arms trying; an object to pick up is reached
;;;   through the whole pre-grasp, grasp and lift sequence of a grasp, as
;;;   picking it up moves.  Any other target is reached with the tool
;;;   level, pointing from the base at it.  (arm ?arm) and (grasp ?grasp)
;;;   restrict the arms and grasps tried.
;;; - visible-for: the head can turn to the target and the camera then sees
;;;   it: at least `*perception-visibility-threshold*' of the target object's
;;;   pixels, or for a location, nothing in front of its point.

(defparameter *visible-point-tolerance* 0.05d0
  "How far in front of a target point (m) a surface may be and still count as
the target's: a point on a counter is seen on the counter.")

(defparameter *visible-point-window* 1
  "The half size in pixels of the window around the image centre a target
point is looked for in: 1 is 3 x 3 pixels.")

(defun validator-robot ()
  "The robot of the current world whose base poses location designators describe, or NIL."
  (and btr:*current-bullet-world* (btr:object btr:*current-bullet-world* desig:*robot-name*)))

(defun call-with-robot-at (robot pose function)
  "Call FUNCTION with the btr ROBOT's base at POSE, its joints as FUNCTION
leaves them; the base and the joints are put back afterwards."
  (let ((old-pose (btr:pose robot))
        (old-joints (btr:joint-states robot)))
    (setf (btr:pose robot) (planar-base-pose pose))
    (unwind-protect (funcall function)
      (btr:set-robot-state-from-joints old-joints robot)
      (setf (btr:pose robot) old-pose))))

(defun designator-world-object (value)
  "The world object the property VALUE (an object designator or a name) names, or NIL."
  (let ((name (if (typep value 'desig:object-designator)
                  (desig:object-designator-name value)
                  value)))
    (and name (symbolp name) (btr:object btr:*current-bullet-world* name))))

(defun designator-object-type (value)
  "The object type the property VALUE (an object designator or a name) names, or NIL."
  (or (and (typep value 'desig:object-designator) (desig:desig-prop-value value :type))
      (let ((object (designator-world-object value)))
        (and (typep object 'btr:item) (btr:item-type object)))))

(defun base-pose-target (designator)
  "The pose of the target of the base pose DESIGNATOR, its (location ...) or
else its (object ...), or NIL."
  (let ((value (or (desig:desig-prop-value designator :location)
                   (desig:desig-prop-value designator :object))))
    (and value (desig:target-pose value))))

(defun reaching-arms (robot designator object)
  "The arms to try reaching with for DESIGNATOR: its (arm ...), else the arm
holding OBJECT, else the arms whose grippers are free, else both."
  (let ((arm (desig:desig-prop-value designator :arm)))
    (cond (arm (alexandria:ensure-list arm))
          ((and object (car (rassoc object (held-objects robot)))) (list (car (rassoc object (held-objects robot)))))
          ((remove-if (lambda (arm) (gripper-object robot arm)) *arms*))
          (t *arms*))))

(defun facing-tool-pose (base-pose target)
  "The tool pose at TARGET's position, level, pointing from BASE-POSE at it."
  (let ((from (cl-tf:origin base-pose))
        (to (cl-tf:origin target)))
    (cl-tf:make-pose to (cl-tf:axis-angle->quaternion
                         (cl-tf:make-3d-vector 0 0 1)
                         (atan (- (cl-tf:y to) (cl-tf:y from)) (- (cl-tf:x to) (cl-tf:x from)))))))

(defun reaching-goals (designator base-pose target type)
  "The tool poses in the map that reach TARGET (a pose) for DESIGNATOR from BASE-POSE:
the grasp poses of TYPE, when it has grasps, else the level tool pose."
  (let* ((grasp (desig:desig-prop-value designator :grasp))
         (grasps (and type (if grasp (list grasp) (object-type-grasps type)))))
    (if grasps
        (mapcar (lambda (name) (object-relative->map target (grasp-pose type name))) grasps)
        (list (facing-tool-pose base-pose target)))))

(defun picking-up-grasps (robot designator object type)
  "The grasps by which an arm must be able to pick up OBJECT, of TYPE, from
the base poses of DESIGNATOR: its (grasp ...), else all of TYPE's.  NIL
unless DESIGNATOR reaches for an (object ...) alone, which ROBOT does not
hold, of a type with grasps."
  (and type
       (null (desig:desig-prop-value designator :location))
       (not (and object (rassoc object (held-objects robot))))
       (let ((grasp (desig:desig-prop-value designator :grasp)))
         (if grasp (list grasp) (object-type-grasps type)))))

(defun reachable-for-validator (designator pose)
  "Accept a base POSE of a (reachable-for ...) DESIGNATOR from which an arm
reaches its target without collisions; reject it otherwise.  An object to
be picked up is reached when an arm goes through the whole pre-grasp, grasp
and lift sequence of one of its grasps (see `grasp-configurations'), as
picking it up will."
  (let ((robot (validator-robot))
        (target (and (desig:desig-prop-value designator :reachable-for) (base-pose-target designator))))
    (if (not (and robot target))
        :unknown
        (let* ((object-value (desig:desig-prop-value designator :object))
               (object (and object-value (designator-world-object object-value)))
               (type (and object-value (designator-object-type object-value)))
               (grasps (picking-up-grasps robot designator object type))
               (goals (unless grasps (reaching-goals designator pose target type)))
               (arms (reaching-arms robot designator object)))
          (call-with-robot-at
           robot pose
           (lambda ()
             (if (loop for arm in arms
                       thereis (if grasps
                                   (loop for grasp in grasps
                                         thereis (grasp-configurations robot arm type grasp target
                                                                       :object object :torso :search))
                                   (loop for goal in goals
                                         thereis (reachable-p robot arm goal
                                                              :torso :search
                                                              :allowed-collisions
                                                              (and object (gripper-allowed-collisions arm object))))))
                 :accept
                 :reject)))))))

(defun visible-point-p (robot point)
  "True when ROBOT's camera, looking at POINT, sees nothing in front of it."
  (let* ((camera (perception-camera robot))
         (image (btr:render-camera-view (btr:world robot) camera :outputs '(:depth)))
         (depth (btr:camera-image-depth image))
         (width (btr:camera-image-width image))
         (height (btr:camera-image-height image))
         (distance (cl-tf:v-dist point (cl-tf:origin (btr:camera-pose camera))))
         (clear 0)
         (count 0))
    (loop for row from (- (floor height 2) *visible-point-window*) to (+ (floor height 2) *visible-point-window*)
          do (loop for column from (- (floor width 2) *visible-point-window*)
                     to (+ (floor width 2) *visible-point-window*)
                   for seen = (aref depth (+ (* row width) column))
                   do (incf count)
                      (when (or (zerop seen) (>= seen (- distance *visible-point-tolerance*)))
                        (incf clear))))
    (>= (/ clear count) *perception-visibility-threshold*)))

(defun visible-for-validator (designator pose)
  "Accept a base POSE of a (visible-for ...) DESIGNATOR from which the robot,
turning its head, sees its target; reject it otherwise."
  (let ((robot (validator-robot))
        (target (and (desig:desig-prop-value designator :visible-for) (base-pose-target designator))))
    (if (not (and robot target))
        :unknown
        (let ((object (and (null (desig:desig-prop-value designator :location))
                           (designator-world-object (desig:desig-prop-value designator :object)))))
          (call-with-robot-at
           robot pose
           (lambda ()
             (multiple-value-bind (pan tilt) (head-angles robot (cl-tf:origin target))
               (cond ((null pan) :reject)
                     (t (btr:set-robot-state-from-joints (list (cons *head-pan-joint* pan)
                                                               (cons *head-tilt-joint* tilt))
                                                         robot)
                        (if (if object
                                (>= (btr:object-visibility-percentage
                                     (btr:calculate-object-visibility (btr:world robot)
                                                                      (perception-camera robot) object))
                                    *perception-visibility-threshold*)
                                (visible-point-p robot (cl-tf:origin target)))
                            :accept
                            :reject))))))))))

(desig:register-location-validator 'reachable-for-validator 'reachable-for-validator
                                   :priority 70 :properties '(:arm :grasp)
                                   :documentation "Rejects reachable-for base poses from which no arm reaches the target (IK with collision checks, torso search).")

(desig:register-location-validator 'visible-for-validator 'visible-for-validator
                                   :priority 60
                                   :documentation "Rejects visible-for base poses from which the camera, the head turned to the target, does not see it.")
