;;;; The projection clock: the simulated seconds a projected run has taken, advanced by every motion.

(in-package #:cram-xform.robot)

;;; Projection teleports: a motion happens at once in the world, and the clock
;;; is what says how long it would have taken.  `with-projected-robot' binds a
;;; clock and points cpl:*projection-clock* at it, so that task tree nodes,
;;; designator timestamps and motion records all read the same time.

(defstruct (projection-clock (:constructor make-projection-clock (&key (time 0d0))))
  "The clock of one projected run: TIME, the projection seconds since the
run started, and MOTION-COUNT, how many motions it has stamped."
  (time 0d0 :type double-float)
  (motion-count 0 :type fixnum))

(setf (documentation 'make-projection-clock 'function)
      "A new projection clock standing at TIME seconds (0 by default)."
      (documentation 'projection-clock-p 'function) "True for a `projection-clock'."
      (documentation 'projection-clock-time 'function)
      "The projection seconds the clock CLOCK stands at."
      (documentation 'projection-clock-motion-count 'function)
      "How many motions the clock CLOCK has stamped.")

(defvar *current-projection-clock* nil
  "The `projection-clock' of the projected run in this thread, NIL outside one.")

(defun current-projection-clock ()
  "The clock of the projected run in this thread; an error outside one."
  (or *current-projection-clock*
      (error "There is no projection clock: motions run inside with-projected-robot.")))

(defun projection-time-now ()
  "The time of the current projection clock, 0 when there is none."
  (if *current-projection-clock*
      (projection-clock-time *current-projection-clock*)
      0d0))

(defun advance-projection-clock (seconds &optional (clock (current-projection-clock)))
  "Advance CLOCK by SECONDS (a non-negative real); returns its new time."
  (unless (and (realp seconds) (>= seconds 0))
    (error "A projection clock cannot advance by ~s seconds." seconds))
  (incf (projection-clock-time clock) (coerce seconds 'double-float)))

(defun next-motion-index (&optional (clock (current-projection-clock)))
  "The number of the next motion CLOCK stamps, 0 for its first; counts it."
  (prog1 (projection-clock-motion-count clock)
    (incf (projection-clock-motion-count clock))))

(defmacro with-projection-clock ((&optional (clock '(make-projection-clock))) &body body)
  "Run BODY with CLOCK (by default a new one at 0) as the current projection
clock, which cpl:*projection-clock* reads."
  (let ((variable (gensym "CLOCK")))
    `(let* ((,variable ,clock)
            (*current-projection-clock* ,variable)
            (cpl:*projection-clock* (lambda () (projection-clock-time ,variable))))
       ,@body)))
