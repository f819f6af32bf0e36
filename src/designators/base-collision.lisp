;;;; The base collision validator: a base pose is taken only when the robot, put there, collides with nothing.

(in-package #:cram-xform.designators)

(defun robot-collides-at-p (robot pose)
  "True when ROBOT (a robot object), moved to POSE with its joints as they
are, would touch an object other than the floor links and the objects it
carries.  ROBOT is put back where it was."
  (let ((old-pose (btr:pose robot))
        (allowed (mapcar (lambda (link) (list t t link)) *floor-links*)))
    (unwind-protect
         (progn
           (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:origin pose) (cl-tf:orientation pose)))
           (and (btr:robot-colliding-objects-without-attached robot :allowed-collisions allowed
                                                                    :world (btr:world robot))
                t))
      (setf (btr:pose robot) old-pose))))

(defun base-collision-validator (designator pose)
  "Reject the base poses of reachable-for and visible-for locations at which
the robot (the world's object named `*robot-name*') would collide; without
such a robot in the world there is nothing to check."
  (let ((robot (and (base-pose-designator-p designator) btr:*current-bullet-world*
                    (world-robot btr:*current-bullet-world*))))
    (cond ((null robot) :unknown)
          ((robot-collides-at-p robot pose) :reject)
          (t :unknown))))

(register-location-validator 'base-collision-validator 'base-collision-validator
                             :priority 50
                             :documentation "Rejects base poses at which the robot collides.")
