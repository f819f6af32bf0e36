;;;; What the plans know of the robot: the robot in the world, its arms, what each gripper holds, and the next solution of a location.

(in-package #:cram-xform.plans)

;;; The robot knows which gripper holds what: a held object is attached to
;;; the gripper's tool frame in the world (the grippers process module makes
;;; and breaks that attachment), so the plans read it off the world rather
;;; than keeping a second account that could disagree with it.

(defparameter *arm-preference* '(:right :left)
  "The order in which the plans choose among free arms.")

(defun plan-robot ()
  "The robot the plans move: the object of the current world named
`desig:*robot-name*' (which `with-projected-robot' binds); an error naming
what is missing when there is none."
  (let ((world (or btr:*current-bullet-world*
                   (error "The plans need a world: btr:*current-bullet-world* is NIL."))))
    (or (btr:object world desig:*robot-name*)
        (error "The world ~a has no robot named ~s (desig:*robot-name*)." world desig:*robot-name*))))

(defun held-object (arm &optional (robot (plan-robot)))
  "The world object ROBOT holds in ARM's gripper, or NIL."
  (cram-xform.robot:gripper-object robot arm))

(defun free-arms (&optional (robot (plan-robot)))
  "ROBOT's arms whose grippers hold nothing, in the order of `*arm-preference*'."
  (remove-if (lambda (arm) (held-object arm robot)) *arm-preference*))

(defun object-world-object (designator)
  "The world object the object DESIGNATOR references (by its name, once
perception or a plan has resolved it), or NIL."
  (let ((name (desig:object-designator-name designator)))
    (and name btr:*current-bullet-world* (btr:object btr:*current-bullet-world* name))))

(defun object-arm (designator &optional (robot (plan-robot)))
  "The arm whose gripper holds the object the object DESIGNATOR references, or NIL."
  (let ((object (object-world-object designator)))
    (and object
         (find-if (lambda (arm) (eq object (held-object arm robot))) *arm-preference*))))

(defun arm-parked-p (arm &optional (robot (plan-robot)))
  "True when ROBOT's ARM stands in the parked pose."
  (every (lambda (entry)
           (< (abs (- (btr:joint-state robot (car entry)) (cdr entry))) 1d-3))
         (cram-xform.robot:parked-arm-positions arm)))

(defun arms-parked-p (&optional (robot (plan-robot)))
  "True when both of ROBOT's arms stand in the parked pose."
  (every (lambda (arm) (arm-parked-p arm robot)) cram-xform.robot:*arms*))

(defun next-location-solution (designator)
  "The designator of the next solution of the location DESIGNATOR, or NIL
when it has none (its solutions ran out, or it cannot be resolved)."
  (handler-case (desig:next-solution designator)
    (desig:designator-error () nil)))
