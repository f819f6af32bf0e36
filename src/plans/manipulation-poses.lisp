;;;; Where the gripper goes to take and to put down an object: the grasp an arm can reach, the tool poses of a placement and the one an arm can reach.

(in-package #:cram-xform.plans)

;;; Picking up follows the robot layer's grasps (pre-grasp, grasp, lift).
;;; Putting down follows the way the object is held: the tool frame goes to
;;; the target pose of the object composed with the inverse of the object's
;;; pose in the tool frame, first from above (the reverse of lifting), and
;;; retracts back along its approach (the reverse of the pre-grasp).  The
;;; target's position is kept; of its orientation, the turn about z may be
;;; taken as given or turned half round, since a box or a cup stands on the
;;; same place either way and the robot may face the target from either side.

(defun pose-in-map (pose)
  "POSE as a pose-stamped in the map, stamped with the projection time."
  (cl-tf:make-pose-stamped desig:*map-frame* (cpl:projection-time)
                           (cl-tf:origin pose) (cl-tf:orientation pose)))

(defun held-object-offset (robot arm object)
  "The pose of OBJECT in the frame of ROBOT's ARM tool frame, as it is now."
  (cl-tf:transform-pose (cl-tf:transform-inv
                         (cl-tf:pose->transform (cram-xform.robot:tool-frame-pose robot arm)))
                        (btr:pose object)))

(defun placing-tool-poses (object-pose offset)
  "The tool frame poses in the map for putting an object held at OFFSET (its
pose in the tool frame) down at OBJECT-POSE, in the order the gripper takes
them: above the place, at the place, and retracted back along the approach."
  (let* ((place (cl-tf:transform->pose
                 (cl-tf:transform* (cl-tf:pose->transform object-pose)
                                   (cl-tf:transform-inv (cl-tf:pose->transform offset)))))
         (approach (cl-tf:rotate (cl-tf:orientation place) (cl-tf:make-3d-vector 1 0 0))))
    (list (pose-in-map (cram-xform.robot:lifted place))
          (pose-in-map place)
          (pose-in-map (cl-tf:make-pose (cl-tf:v- (cl-tf:origin place)
                                                  (cl-tf:v* approach cram-xform.robot:*pre-grasp-distance*))
                                        (cl-tf:orientation place))))))

(defun reachable-sequence-p (robot arm poses allowed-collisions)
  "True when ROBOT's ARM reaches each of POSES in turn, free of collisions but
ALLOWED-COLLISIONS, the torso searched for the first and kept for the others."
  (let ((seed nil)
        (torso :search))
    (dolist (pose poses t)
      (let ((solution (cram-xform.robot:reachable-p robot arm pose
                                                    :seed seed :torso torso
                                                    :allowed-collisions allowed-collisions)))
        (unless solution
          (return nil))
        (setf seed (remove cram-xform.robot:*torso-joint* solution :key #'car :test #'string=)
              torso (cdr (assoc cram-xform.robot:*torso-joint* solution :test #'string=)))))))

(defparameter *pre-grasp-opening-margin* 0.02d0
  "How much wider (m) than the object held by the grasp the gripper opens before grasping.")

(defun pre-grasp-opening (type grasp)
  "The gripper opening for grasping an object of TYPE by GRASP: the holding
opening plus `*pre-grasp-opening-margin*', at most fully open."
  (min cram-xform.robot:*gripper-open-position*
       (+ (cram-xform.robot:grasp-gripper-opening type grasp) *pre-grasp-opening-margin*)))

(defun feasible-grasp (robot object arms &optional grasps)
  "The first of GRASPS (by default the grasps of OBJECT's type, side grasps
before the top one) and of ARMS with which ROBOT, standing where it stands, its gripper opened for the
grasp, reaches OBJECT (a world item) through the pre-grasp, grasp and lift
poses free of collisions, as three values (arm grasp configurations), the
configurations being the joint states found for the three poses (see
`cram-xform.robot:grasp-configurations'); NIL when none does."
  (let* ((type (btr:item-type object))
         (grasps (or grasps (cram-xform.robot:object-type-grasps type)))
         (pose (btr:pose object)))
    (dolist (grasp grasps (values nil nil nil))
      (dolist (arm arms)
        (let ((configurations
                (cram-xform.robot:with-joint-states
                    (robot (list (cons (cram-xform.robot:gripper-joint arm)
                                       (pre-grasp-opening type grasp))))
                  (cram-xform.robot:grasp-configurations robot arm type grasp pose
                                                         :object object :torso :search))))
          (when configurations
            (return-from feasible-grasp (values arm grasp configurations))))))))

(defun held-grasp (robot arm object)
  "The grasp of OBJECT's type by which ROBOT's ARM holds OBJECT: the one whose
tool orientation in the object's frame is nearest to how it holds it now."
  (let* ((type (btr:item-type object))
         (held (cl-tf:orientation (cl-tf:transform->pose
                                   (cl-tf:transform-inv
                                    (cl-tf:pose->transform (held-object-offset robot arm object)))))))
    (first (sort (copy-list (cram-xform.robot:object-type-grasps type)) #'<
                 :key (lambda (grasp)
                        (cl-tf:angle-between-quaternions
                         held (cl-tf:orientation (cram-xform.robot:grasp-pose type grasp))))))))

(defun turned-half-round (pose)
  "POSE turned by pi about the vertical through its origin."
  (cl-tf:make-pose (cl-tf:origin pose)
                   (cl-tf:q* (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) pi)
                             (cl-tf:orientation pose))))

(defun feasible-placement (robot arm object target-pose)
  "How ROBOT, standing where it stands, can put OBJECT, held in ARM's gripper,
down at TARGET-POSE: two values, the object's pose there (TARGET-POSE, or it
turned half round about z) and the tool poses of `placing-tool-poses', the
first that ARM reaches free of collisions; NIL when neither is."
  (let ((offset (held-object-offset robot arm object))
        (allowed (cram-xform.robot:gripper-allowed-collisions arm object)))
    (dolist (candidate (list target-pose (turned-half-round target-pose)) (values nil nil))
      (let ((tool-poses (placing-tool-poses candidate offset)))
        (when (reachable-sequence-p robot arm tool-poses allowed)
          (return (values (pose-in-map candidate) tool-poses)))))))

(defparameter *lift-heights* '(0.1d0 0.06d0 0.03d0)
  "The heights (m) picking-up tries to lift a grasped object by, highest first.")

(defun clear-lift-pose (robot arm grasp-pose object)
  "The tool pose in the map that lifts OBJECT, held in ROBOT's ARM gripper at
GRASP-POSE, by the highest of `*lift-heights*' at which ARM reaches free of
collisions and OBJECT touches nothing but the robot (under a fridge shelf
there is little room above a tall box); the lowest when none is.  The second
value is the joint states found reaching it, NIL for the lowest."
  (let ((allowed (cram-xform.robot:gripper-allowed-collisions arm object)))
    (dolist (height *lift-heights*
                    (values (pose-in-map (cram-xform.robot:lifted grasp-pose (car (last *lift-heights*))))
                            nil))
      (let ((solution (cram-xform.robot:reachable-p
                       robot arm (cram-xform.robot:lifted grasp-pose height)
                       :allowed-collisions allowed)))
        (when (and solution
                   (cram-xform.robot:with-joint-states (robot solution)
                     (null (cram-xform.robot:robot-world-collisions robot))))
          (return (values (pose-in-map (cram-xform.robot:lifted grasp-pose height)) solution)))))))
