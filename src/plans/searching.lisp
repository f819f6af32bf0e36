;;;; The searching plan (thesis section 2.2.4): go where the place to search is visible, look at it, detect the object; the next place when it is not there.

(in-package #:cram-xform.plans)

(defparameter *search-retries* 5
  "How many other places searching tries after the object was not found at one.")

(defun search-for-object (?object-designator ?search-location)
  "Search for the object ?OBJECT-DESIGNATOR describes at the location
?SEARCH-LOCATION: navigate to a base pose from which the location's pose is
visible, look at it and detect the object.  When it is not seen there (or
the robot cannot get there or look there), take the location's next solution
and search again, up to `*search-retries*' times; when the attempts or the
location's solutions run out, fail with object-nowhere-to-be-found.  Returns
the object's designator, resolved to what perception saw."
  (cpl:with-retry-counters ((attempts *search-retries*))
    (cpl:with-failure-handling
        (((or common-fail:object-not-found common-fail:navigation-failure
              common-fail:looking-failure common-fail:designator-error)
          (failure)
           (cpl:do-retry attempts
             (let ((next (next-location-solution ?search-location)))
               (when next
                 (setf ?search-location next)
                 (cpl:retry))))
           (cpl:fail 'common-fail:object-nowhere-to-be-found
                     :object ?object-designator
                     :description (format nil "Searching found ~a at none of the places it tried (last: ~a)"
                                          ?object-designator (common-fail:error-description failure)))))
      (let* ((?pose-search-location (desig:reference ?search-location))
             (?navigation-location
               (desig:a location
                        (visible-for pr2)
                        (location (desig:a location (pose ?pose-search-location))))))
        (exe:perform (desig:an action (type navigating) (location ?navigation-location)))
        (exe:perform (desig:an action (type looking)
                               (target (desig:a location (pose ?pose-search-location)))))
        (exe:perform (desig:an action (type detecting) (object ?object-designator)))))))
