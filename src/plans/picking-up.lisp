;;;; The picking-up plan: open the gripper, reach the pre-grasp pose, the grasp pose, grip (the object is then attached to the gripper), lift.

(in-package #:cram-xform.plans)

(defun arm-tcp-motion (arm ?pose &optional ?object)
  "The moving-tcp motion designator taking ARM's tool frame to ?POSE; with
?OBJECT (an object designator), the gripper may touch it."
  (let ((?left (and (eq arm :left) ?pose))
        (?right (and (eq arm :right) ?pose)))
    (if ?object
        (desig:a motion (type moving-tcp)
                 (when ?left (left-pose ?left))
                 (when ?right (right-pose ?right))
                 (collision-mode allow-hand)
                 (collision-object ?object))
        (desig:a motion (type moving-tcp)
                 (when ?left (left-pose ?left))
                 (when ?right (right-pose ?right))
                 (collision-mode avoid-all)))))

(defun object-type-and-pose (?object)
  "The type and the pose (two values) the object designator ?OBJECT
references, as perception last saw it; a designator error when it references
nothing yet."
  (let ((data (desig:reference ?object)))
    (values (desig:object-type data) (desig:object-pose data))))

(defun pick-up (?object ?arm ?grasp)
  "Pick up the object ?OBJECT (a resolved object designator) with ?ARM by the
grasp ?GRASP (a grasp name of its type): open the gripper (as wide as the
grasp needs, see `pre-grasp-opening'), move the tool to
the pre-grasp pose, to the grasp pose, grip (which attaches the object to the
gripper) and lift (as high as the room above allows, see `clear-lift-pose').  When gripping closes on nothing, the gripper opens again
and gripping-failed goes up; an arm that cannot reach a pose fails with the
arm's ik-failure, for the caller to try another grasp or base pose.  Returns
?OBJECT."
  (multiple-value-bind (type pose) (object-type-and-pose ?object)
    (destructuring-bind (pre-grasp grasp &rest lift) (cram-xform.robot:grasp-poses type ?grasp pose)
      (declare (ignore lift))
      ;; Fully open, the lower finger of the tray's rim grasp would hit the
      ;; counter under the tray.
      (let ((?width (pre-grasp-opening type ?grasp)))
        (exe:perform (desig:a motion (type opening-gripper) (gripper ?arm) (position ?width))))
      (exe:perform (arm-tcp-motion ?arm (pose-in-map pre-grasp)))
      (exe:perform (arm-tcp-motion ?arm (pose-in-map grasp) ?object))
      (cpl:with-failure-handling
          ((common-fail:gripping-failed ()
             (exe:perform (desig:a motion (type opening-gripper) (gripper ?arm)))))
        (exe:perform (desig:a motion (type gripping) (gripper ?arm) (object ?object))))
      (exe:perform (arm-tcp-motion ?arm (clear-lift-pose (plan-robot) ?arm grasp
                                                         (object-world-object ?object))
                                   ?object))
      ?object)))
