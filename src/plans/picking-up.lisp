;;;; The picking-up plan: open the gripper, reach the pre-grasp pose, the grasp pose, grip (the object is then attached to the gripper), lift.

(in-package #:cram-xform.plans)

(defun arm-tcp-motion (arm ?pose &optional ?object configuration)
  "The moving-tcp motion designator taking ARM's tool frame to ?POSE; with
?OBJECT (an object designator), the gripper may touch it; with CONFIGURATION
(the joint states a check found reaching ?POSE), the motion starts its IK there."
  (let ((?left (and (eq arm :left) ?pose))
        (?right (and (eq arm :right) ?pose))
        (?left-configuration (and (eq arm :left) configuration))
        (?right-configuration (and (eq arm :right) configuration)))
    (if ?object
        (desig:a motion (type moving-tcp)
                 (when ?left (left-pose ?left))
                 (when ?right (right-pose ?right))
                 (collision-mode allow-hand)
                 (collision-object ?object)
                 (when ?left-configuration (left-configuration ?left-configuration))
                 (when ?right-configuration (right-configuration ?right-configuration)))
        (desig:a motion (type moving-tcp)
                 (when ?left (left-pose ?left))
                 (when ?right (right-pose ?right))
                 (collision-mode avoid-all)
                 (when ?left-configuration (left-configuration ?left-configuration))
                 (when ?right-configuration (right-configuration ?right-configuration))))))

(defun object-type-and-pose (?object)
  "The type and the pose (two values) the object designator ?OBJECT
references, as perception last saw it; a designator error when it references
nothing yet."
  (let ((data (desig:reference ?object)))
    (values (desig:object-type data) (desig:object-pose data))))

(defun pick-up (?object ?arm ?grasp &optional ?configurations)
  "Pick up the object ?OBJECT (a resolved object designator) with ?ARM by the
grasp ?GRASP (a grasp name of its type): open the gripper (as wide as the
grasp needs, see `pre-grasp-opening'), move the tool to
the pre-grasp pose, to the grasp pose, grip (which attaches the object to the
gripper) and lift (as high as the room above allows, see `clear-lift-pose').  When gripping closes on nothing, the gripper opens again
and gripping-failed goes up; an arm that cannot reach a pose fails with the
arm's ik-failure, for the caller to try another grasp or base pose.
?CONFIGURATIONS, when given, are the joint states a check found for the
pre-grasp and grasp poses (see `feasible-grasp'): the motions there start
from them, as the lift starts from what `clear-lift-pose' found, so that
the motions do what the checks found possible.  Returns ?OBJECT."
  (multiple-value-bind (type pose) (object-type-and-pose ?object)
    (destructuring-bind (pre-grasp grasp &rest lift) (cram-xform.robot:grasp-poses type ?grasp pose)
      (declare (ignore lift))
      ;; Fully open, the lower finger of the tray's rim grasp would hit the
      ;; counter under the tray.
      (let ((?width (pre-grasp-opening type ?grasp)))
        (exe:perform (desig:a motion (type opening-gripper) (gripper ?arm) (position ?width))))
      (exe:perform (arm-tcp-motion ?arm (pose-in-map pre-grasp) nil (first ?configurations)))
      (exe:perform (arm-tcp-motion ?arm (pose-in-map grasp) ?object (second ?configurations)))
      (cpl:with-failure-handling
          ((common-fail:gripping-failed ()
             (exe:perform (desig:a motion (type opening-gripper) (gripper ?arm)))))
        (exe:perform (desig:a motion (type gripping) (gripper ?arm) (object ?object))))
      (multiple-value-bind (lift lift-configuration)
          (clear-lift-pose (plan-robot) ?arm grasp (object-world-object ?object))
        (exe:perform (arm-tcp-motion ?arm lift ?object lift-configuration)))
      ?object)))
