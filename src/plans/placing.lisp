;;;; The placing plan: reach above the place, put the object there, open the gripper (detaching it), retract, close the empty gripper, and check that the object stands still.

(in-package #:cram-xform.plans)

;;; The grippers process module lets go of an object when the gripper opens,
;;; attaches it to a carrier (a tray) it is put on, and already reports an
;;; object that does not stand still.  Placing still retracts the arm before
;;; it gives up on such an object, and checks what it put down once more
;;; after the retract, when the arm no longer touches it.  A carrier put down
;;; lets go of what it carried: those objects stand on their own again (the
;;; thesis wipes the carrier's attachment list), and must stand still too.

(defparameter *placement-check-seconds* 0.5d0
  "The seconds of simulation through which a placed object must stand still.")

(defun release-carried-objects (carrier)
  "Detach the objects attached to the world object CARRIER, so that they stand
on their own; returns them."
  (let ((world (btr:world carrier)))
    (mapcar (lambda (name)
              (let ((object (btr:find-object name world)))
                (btr:detach-object carrier object)
                object))
            (btr:attached-objects carrier))))

(defun unstable-failure (?object description)
  "Fail with object-unstable about the object designator ?OBJECT."
  (cpl:fail 'common-fail:object-unstable :object ?object :description description))

(defun place (?object ?target ?arm)
  "Put the object ?OBJECT (an object designator) held in ?ARM's gripper (by
default the gripper holding it) down at the location designator ?TARGET:
reach above the place, move the object there, open the gripper (which lets
go of it), retract, close the empty gripper (the robot moves on with its
grippers closed, as it starts) and check that the object and what it carried
stand still, failing
with object-unstable otherwise.  Fails with ik-failure when the arm cannot
put it down from where the robot stands, for the caller to try another base
pose.  Returns ?OBJECT, resolved to the pose it was put at."
  (let* ((robot (plan-robot))
         (object (or (object-world-object ?object)
                     (cpl:fail 'common-fail:object-undeliverable
                               :object ?object
                               :description (format nil "~a references no object of the world" ?object))))
         (?arm (or ?arm (object-arm ?object robot)
                   (cpl:fail 'common-fail:object-undeliverable
                             :object ?object
                             :description (format nil "No gripper holds ~a" ?object))))
         (target-pose (desig:reference ?target)))
    (multiple-value-bind (placed-pose tool-poses)
        (feasible-placement robot ?arm object target-pose)
      (unless placed-pose
        (cpl:fail 'common-fail:ik-failure
                  :object ?object :pose target-pose
                  :description (format nil "The ~(~a~) arm cannot put ~a down at ~a from the base pose ~a"
                                       ?arm (btr:name object) target-pose (btr:pose robot))))
      (destructuring-bind (above place retract) tool-poses
        (exe:perform (arm-tcp-motion ?arm above ?object))
        (exe:perform (arm-tcp-motion ?arm place ?object))
        (let ((unstable nil))
          (cpl:with-failure-handling
              ((common-fail:object-unstable (failure)
                 (setf unstable failure)
                 (return)))
            (exe:perform (desig:a motion (type opening-gripper) (gripper ?arm))))
          (exe:perform (arm-tcp-motion ?arm retract ?object))
          (exe:perform (desig:a motion (type closing-gripper) (gripper ?arm)))
          (let ((carried (release-carried-objects object)))
            (when unstable
              (unstable-failure ?object (common-fail:error-description unstable)))
            (unless (btr:stable-p (btr:world object) (cons object carried)
                                  :seconds *placement-check-seconds*)
              (unstable-failure ?object (format nil "~a~@[ or what it carried (~{~a~^, ~})~] did not stand still where it was put"
                                                (btr:name object) (mapcar #'btr:name carried)))))))
      (desig:resolve-object-designator (desig:current-desig ?object)
                                       :name (btr:name object)
                                       :pose (pose-in-map (btr:pose object)))
      ?object)))
