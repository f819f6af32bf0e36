;;;; The PR2's grippers in a btr world: opening and closing them, and the object each one holds.

(in-package #:cram-xform.robot)

;;; "This object in this gripper" is a btr attachment of the object to the
;;; arm's tool frame link: the object then follows the arm and its bodies stop
;;; falling until it is released.

(defun set-gripper-opening (robot arm opening)
  "Set the btr ROBOT's ARM gripper to OPENING metres between the finger tips
(clamped to 0 .. `*gripper-open-position*')."
  (btr:set-robot-state-from-joints (list (cons (gripper-joint arm) opening)) robot)
  (btr:joint-state robot (gripper-joint arm)))

(defun open-gripper (robot arm)
  "Open ARM's gripper fully."
  (set-gripper-opening robot arm *gripper-open-position*))

(defun close-gripper (robot arm)
  "Close ARM's gripper (empty)."
  (set-gripper-opening robot arm *gripper-closed-position*))

(defun gripper-object (robot arm)
  "The object the btr ROBOT holds in ARM's gripper, or NIL."
  (let ((world (btr:world robot))
        (link (tool-frame arm)))
    (loop for name in (btr:attached-objects robot)
          for object = (btr:find-object name world)
          when (equal link (btr:object-attached robot object))
            return object)))

(defun hold-object (robot arm object &key type grasp)
  "Make the btr ROBOT hold OBJECT (an object or a name) in ARM's gripper: the
fingers close to the width of OBJECT's TYPE for GRASP when both are given (else
they stay as they are), and OBJECT is attached to ARM's tool frame where it is
now.  An error when the gripper already holds something else."
  (let* ((object (btr:find-object object (btr:world robot)))
         (held (gripper-object robot arm)))
    (when (and held (not (eq held object)))
      (error "The ~(~a~) gripper of ~a already holds ~a." arm (btr:name robot) (btr:name held)))
    (when (and type grasp)
      (set-gripper-opening robot arm (grasp-gripper-opening type grasp)))
    (btr:attach-object robot object :link (tool-frame arm))
    object))

(defun release-object (robot arm)
  "Open ARM's gripper and let go of the object it holds; returns that object or NIL."
  (let ((object (gripper-object robot arm)))
    (open-gripper robot arm)
    (when object
      (btr:detach-object robot object))
    object))
