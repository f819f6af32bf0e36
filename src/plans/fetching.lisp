;;;; The fetching plan: search for the object, go where an arm reaches it, pick it up with a free arm, park.

(in-package #:cram-xform.plans)

(defparameter *fetch-retries* 6
  "How many other base poses fetching tries when no free arm can pick the object up from one.")

(defun unreachable-here (?object object arms)
  "Fail with ik-failure: none of ARMS reaches the world OBJECT of ?OBJECT from here."
  (cpl:fail 'common-fail:ik-failure
            :object ?object
            :description (format nil "From the base pose ~a no grasp of the ~{~(~a~)~^ or ~} arm reaches ~a"
                                 (btr:pose (plan-robot)) arms (btr:name object))))

(defun recover-arms (?arms)
  "Park ?ARMS after a failed manipulation, so that the robot can move on;
an arm that cannot park stays where it is."
  (handler-case (exe:perform (desig:an action (type parking-arms) (arms ?arms)))
    (common-fail:manipulation-failure () nil)))

(defun fetch (?object ?location ?arm ?grasp)
  "Fetch the object ?OBJECT (an object designator) from the location
?LOCATION: search for it there, navigate to a base pose from which a free arm
(?ARM when given) reaches it, pick it up with the first free arm and grasp
(?GRASP when given) that reach it from there, and park the arms.  When the
arms cannot pick it up from a base pose, or the robot cannot stand there,
try the next base pose (newly sampled when the sampled ones ran out), up
to `*fetch-retries*' times; then fail with object-unfetchable.  Fails with
object-nowhere-to-be-found when searching does.  Returns ?OBJECT, now
resolved and held."
  (let* ((?found (exe:perform (desig:an action (type searching)
                                        (object ?object) (location ?location))))
         (object (object-world-object ?found))
         (arms (if ?arm (list ?arm) (free-arms))))
    (unless (and arms (notany #'held-object arms))
      (cpl:fail 'common-fail:object-unfetchable
                :object ?object
                :description (format nil "No free gripper to fetch ~a with" ?object)))
    (let ((?reach-location (desig:a location (reachable-for pr2) (object ?found)
                                    (when ?arm (arm ?arm)) (when ?grasp (grasp ?grasp)))))
      (cpl:with-retry-counters ((base-pose-retries *fetch-retries*))
        (cpl:with-failure-handling
            (((or common-fail:manipulation-failure common-fail:navigation-failure
                  common-fail:designator-error)
              (failure)
              ;; The base poses are sampled: when the sampled ones ran out
              ;; (the validator, which checks the whole pick-up, rejected
              ;; them all), newly sampled ones may still reach the object.
              (cpl:do-retry base-pose-retries
                (when (typep failure 'common-fail:manipulation-failure)
                  (recover-arms arms))
                (setf ?reach-location (or (next-location-solution ?reach-location)
                                          (desig:copy-designator ?reach-location)))
                (cpl:retry))
              (cpl:fail 'common-fail:object-unfetchable
                        :object ?object
                        :description (format nil "Fetching ~a failed at every base pose it tried (last: ~a)"
                                             ?object (common-fail:error-description failure)))))
          (exe:perform (desig:an action (type navigating) (location ?reach-location)))
          (multiple-value-bind (?chosen-arm ?chosen-grasp ?configurations)
              (feasible-grasp (plan-robot) object arms (and ?grasp (list ?grasp)))
            (unless ?chosen-arm
              (unreachable-here ?found object arms))
            (exe:perform (desig:an action (type picking-up)
                                   (object ?found) (arm ?chosen-arm) (grasp ?chosen-grasp)
                                   (configurations ?configurations)))))))
    (park-arms-backing-off)
    ?object))
