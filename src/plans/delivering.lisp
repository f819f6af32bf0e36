;;;; The delivering plan: go where the arm holding the object reaches the target, put it down there, park.

(in-package #:cram-xform.plans)

(defparameter *delivery-retries* 6
  "How many other base poses delivering tries when the arm cannot put the object down from one.")

(defparameter *target-retries* 3
  "How many other solutions of the target location delivering tries when no
base pose lets it put the object down at one.")

(defun deliver (?object ?target ?arm)
  "Deliver the object ?OBJECT (an object designator) the robot holds to the
location ?TARGET: navigate to a base pose from which the arm holding it
(?ARM when given) reaches the target with the grasp it holds it by, put it
down there and park the arms.  When the arm cannot put it down from a base
pose, or the robot cannot stand there, try the next base pose, up to
`*delivery-retries*' times, then (or when no base pose reaches the target at
all) the target's next solution, or for a pose the pose turned half round,
up to `*target-retries*' times; then fail with object-undeliverable.  Fails
with object-undeliverable at once when no gripper (not ?ARM, when given)
holds the object, and with object-unstable when it does not stand still
where it was put.  Arms left unparked are parked first.  Returns ?OBJECT."
  (let* ((object (object-world-object ?object))
         (?arm (or ?arm (object-arm ?object))))
    (unless (and object ?arm (eq object (held-object ?arm)))
      (cpl:fail 'common-fail:object-undeliverable
                :object ?object
                :description (format nil "~:[No gripper~;The ~:*~(~a~) gripper does not~] hold~:[s~;~] ~a, so it cannot be delivered"
                                     ?arm ?arm ?object)))
    ;; An arm left unparked after fetching (no room to park it there) may
    ;; park here, before the robot looks for a place to stand.
    (unless (arms-parked-p)
      (park-arms-backing-off))
    (let ((?grasp (held-grasp (plan-robot) ?arm object))
          (turned-target nil))
      (labels ((reach-location (?target-location)
                 (desig:a location (reachable-for pr2) (location ?target-location)
                          (object ?object) (arm ?arm) (grasp ?grasp)))
               (next-target (?target-location)
                 ;; The target's next solution; for a pose, once, the pose
                 ;; turned half round, which placing takes as well and from
                 ;; which the robot may reach the object as it holds it.
                 (or (next-location-solution ?target-location)
                     (let ((pose (desig:desig-prop-value ?target-location :pose)))
                       (when (and pose (not turned-target))
                         (setf turned-target t)
                         (let ((?turned (turned-half-round pose)))
                           (desig:a location (pose ?turned))))))))
        (let ((?reach-location (reach-location ?target)))
          (cpl:with-retry-counters ((base-pose-retries *delivery-retries*)
                                    (target-retries *target-retries*))
            (cpl:with-failure-handling
                (((or common-fail:manipulation-failure common-fail:navigation-failure
                      common-fail:designator-error)
                  (failure)
                  (unless (typep failure 'common-fail:object-unstable)
                    (when (typep failure 'common-fail:manipulation-failure)
                      (recover-arms (list ?arm)))
                    ;; A designator error: no base pose reaches this target.
                    (unless (typep failure 'common-fail:designator-error)
                      (cpl:do-retry base-pose-retries
                        (let ((next (next-location-solution ?reach-location)))
                          (when next
                            (setf ?reach-location next)
                            (cpl:retry)))))
                    (cpl:do-retry target-retries
                      (let ((next (next-target ?target)))
                        (when next
                          (setf ?target next
                                ?reach-location (reach-location next))
                          (cpl:reset-counter base-pose-retries)
                          (cpl:retry))))
                    (cpl:fail 'common-fail:object-undeliverable
                              :object ?object
                              :description (format nil "Delivering ~a failed at every base pose and target it tried (last: ~a)"
                                                   ?object (common-fail:error-description failure))))))
              (exe:perform (desig:an action (type navigating) (location ?reach-location)))
              (exe:perform (desig:an action (type placing)
                                     (object ?object) (target ?target) (arm ?arm)))))))))
  (park-arms-backing-off)
  ?object)
