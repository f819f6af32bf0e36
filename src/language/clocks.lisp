;;;; The two clocks task tree nodes are stamped with: the projection clock hook and the wall clock.

(in-package #:cram-xform.language)

(declaim (type function *projection-clock*))

(defvar *projection-clock* (constantly 0d0)
  "A function of no arguments returning the projection time in seconds, as a
double float.  The robot layer binds it while a projected run advances its
clock; outside a projection the clock stands still at 0.  Every task tree node
reads it when it is created, started and ended.")

(declaim (inline projection-time wall-time))

(defun projection-time ()
  "The projection clock's time in seconds, read through `*projection-clock*'."
  (let ((time (funcall *projection-clock*)))
    (if (typep time 'double-float)
        time
        (coerce time 'double-float))))

(defun wall-time ()
  "The wall clock's time in seconds since the Unix epoch, with microseconds."
  (multiple-value-bind (seconds microseconds) (sb-ext:get-time-of-day)
    (+ (coerce seconds 'double-float) (* 1d-6 microseconds))))
