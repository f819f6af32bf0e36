;;;; Running plans against the projection: with-projected-robot binds the world, the robot, the clock and the process modules.

(in-package #:cram-xform.robot)

(defparameter *projection-process-modules*
  '(navigation torso ptu perception grippers arms environment-manipulation)
  "The process modules `with-projected-robot' runs.")

(defun call-with-projected-robot (function)
  "Call FUNCTION with the projected robot running: see `with-projected-robot'."
  (let* ((world (or btr:*current-bullet-world*
                    (error "with-projected-robot needs a world: btr:*current-bullet-world* is NIL.")))
         (robot (or (btr:object world *robot-name*)
                    (error "with-projected-robot finds no robot named ~s in ~a." *robot-name* world))))
    (with-projection-clock ((or *current-projection-clock* (make-projection-clock)))
      (let ((*projected-robot* robot)
            (desig:*robot-name* (btr:name robot))
            (*running-process-modules* *projection-process-modules*))
        (funcall function)))))

(defmacro with-projected-robot (&body body)
  "Run BODY against the projection, as CRAM's with-projected-robot: motion
designators BODY performs are carried out by the projected robot's process
modules (`*projection-process-modules*') in btr:*current-bullet-world*, on the
robot named `*robot-name*' there, and timed by the projection clock: the one
already current, else a new one at 0, which cpl:*projection-clock* reads."
  `(call-with-projected-robot (lambda () ,@body)))

(defmacro with-simulated-robot (&body body)
  "The same as `with-projected-robot', CRAM's other name for it."
  `(with-projected-robot ,@body))
