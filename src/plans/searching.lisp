;;;; The searching plan (thesis section 2.2.4): go where the place to search is visible, look at it, detect the object; the next place when it is not there.

(in-package #:cram-xform.plans)

(defparameter *search-retries* 5
  "How many other places searching tries after the object was not found at one.")

;;; The places to look at are the search location's solutions, sampled
;;; independently: taken one after the other, they cluster by chance, so that
;;; an object at one end of a long surface stayed out of view in every look
;;; while the looks went again and again near the other end (scenario-1-4
;;; tray seed 141: every look at the 1.6 m sink counter went at least 0.45 m
;;; from the tray, which was never more than 41 % in view).  The next
;;; place is therefore the one, among the location's next few solutions,
;;; farthest from every place looked at already: the looks spread over the
;;; surface and cover its ends, and the chance still comes from the
;;; location's own sampling.

(defparameter *search-place-candidates* 8
  "How many of the search location's next solutions searching weighs when
it chooses the next place to look at.")

(defun search-place-point (location)
  "The point of the place to look at the search LOCATION designates."
  (cl-tf:origin (desig:reference location)))

(defun distance-to-nearest (point points)
  "The distance from POINT to the nearest of POINTS; infinitely far when
there are none."
  (if points
      (loop for other in points minimize (cl-tf:v-dist point other))
      sb-ext:double-float-positive-infinity))

(defun next-search-location (location looked-at)
  "The designator of the place to search after the one LOCATION designates:
of LOCATION's next `*search-place-candidates*' solutions, the one farthest
from the nearest of the points LOOKED-AT (the first of them at equal
distances); NIL when LOCATION has no next solution.  Later searches go on
from the chosen solution, so the solutions after it stay candidates."
  (let ((best nil)
        (best-distance -1d0)
        (candidate location))
    (loop repeat *search-place-candidates*
          do (setf candidate (next-location-solution candidate))
          while candidate
          do (let ((distance (distance-to-nearest (search-place-point candidate) looked-at)))
               (when (> distance best-distance)
                 (setf best candidate
                       best-distance distance))))
    best))

(defun search-for-object (?object-designator ?search-location)
  "Search for the object ?OBJECT-DESIGNATOR describes at the location
?SEARCH-LOCATION: navigate to a base pose from which the location's pose is
visible, look at it and detect the object.  When it is not seen there (or
the robot cannot get there or look there), take the next place, the one of
the location's next solutions farthest from the places looked at already
(see `next-search-location'), and search again, up to `*search-retries*'
times; when the attempts or the location's solutions run out, fail with
object-nowhere-to-be-found.  Returns the object's designator, resolved to
what perception saw."
  (let ((looked-at '()))
    (cpl:with-retry-counters ((attempts *search-retries*))
      (cpl:with-failure-handling
          (((or common-fail:object-not-found common-fail:navigation-failure
                common-fail:looking-failure common-fail:designator-error)
            (failure)
             (cpl:do-retry attempts
               (let ((next (next-search-location ?search-location looked-at)))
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
          (push (cl-tf:origin ?pose-search-location) looked-at)
          (exe:perform (desig:an action (type navigating) (location ?navigation-location)))
          (exe:perform (desig:an action (type looking)
                                 (target (desig:a location (pose ?pose-search-location)))))
          (exe:perform (desig:an action (type detecting) (object ?object-designator))))))))
