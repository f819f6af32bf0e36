;;;; Time accounting for benchmarks: how the wall time of a run divides among IK, collision checks, perception and physics.

(in-package #:cram-xform.plans)

;;; The accounted functions are wrapped (SBCL's encapsulation, the mechanism
;;; under trace) only inside `with-time-accounting', so runs outside it pay
;;; nothing.  Calls are timed by the wall clock to the microsecond
;;; (get-internal-real-time advances in steps of milliseconds here).  A call is counted in the category of the outermost accounted
;;; call it happens in, so no second counts twice.  The wrapping is global:
;;; use it where one thread runs, as the benchmarks do.

(defparameter *accounted-functions*
  '((:ik cram-xform.robot:ik)
    (:collisions btr:robot-collisions btr:robot-colliding-objects-without-attached
     btr:find-objects-in-contact btr:contact-p btr:find-all-contacts)
    (:perception btr:calculate-object-visibility btr:render-camera-view)
    (:physics btr:simulate))
  "The categories of accounted time and the functions whose calls they count,
as (category function-name...).")

(defstruct (time-accounts (:constructor make-time-accounts ()))
  "Seconds and calls per category of `*accounted-functions*'."
  (seconds (make-hash-table) :type hash-table)
  (calls (make-hash-table) :type hash-table))

(setf (documentation 'make-time-accounts 'function)
      "New, empty time accounts for `with-time-accounting'.")

(defun time-account-seconds (accounts category)
  "The wall seconds ACCOUNTS counted in CATEGORY (:ik, :collisions, :perception, :physics)."
  (gethash category (time-accounts-seconds accounts) 0d0))

(defun time-account-calls (accounts category)
  "The number of calls ACCOUNTS counted in CATEGORY."
  (gethash category (time-accounts-calls accounts) 0))

(defvar *accounting-inside* nil
  "True while an accounted call runs, so that the calls it makes are not counted again.")

(defun accounting-wrapper (accounts category)
  "The encapsulation adding the time of each outermost call to CATEGORY of ACCOUNTS."
  (lambda (function &rest arguments)
    (if *accounting-inside*
        (apply function arguments)
        (let ((start (cpl:wall-time))
              (*accounting-inside* t))
          (unwind-protect (apply function arguments)
            (incf (gethash category (time-accounts-seconds accounts) 0d0)
                  (- (cpl:wall-time) start))
            (incf (gethash category (time-accounts-calls accounts) 0)))))))

(defun call-with-time-accounting (accounts function)
  "Call FUNCTION with the calls of `*accounted-functions*' counted in ACCOUNTS."
  (let ((wrapped '()))
    (unwind-protect
         (progn
           (loop for (category . names) in *accounted-functions*
                 do (dolist (name names)
                      (when (fboundp name)
                        (sb-int:encapsulate name 'time-accounting (accounting-wrapper accounts category))
                        (push name wrapped))))
           (funcall function))
      (dolist (name wrapped)
        (sb-int:unencapsulate name 'time-accounting)))))

(defmacro with-time-accounting ((accounts) &body body)
  "Run BODY with the wall time of the calls of `*accounted-functions*' added
up, per category, in ACCOUNTS (made with `make-time-accounts'); returns BODY's
values.  Only for one thread at a time: the wrapping is global."
  `(call-with-time-accounting ,accounts (lambda () ,@body)))
