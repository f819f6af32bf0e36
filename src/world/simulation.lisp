;;;; Simulating physics for a while, and whether objects stand still when simulated.

(in-package #:cram-xform.world)

(defparameter *simulation-time-step* 0.01d0
  "The seconds of one simulation step.")

(defun simulate (world seconds &optional (time-step *simulation-time-step*))
  "Simulate WORLD's physics for SECONDS in steps of TIME-STEP, as CRAM's
btr:simulate.  Objects attached to moving objects follow them."
  (let ((steps (round seconds time-step)))
    (ffi:step-physics-world (physics-world world) time-step steps)
    (dolist (object (objects world))
      (when (and (attached-objects object) (null (object-attachment object))
                 (some (lambda (spec) (eq :dynamic (body-spec-kind spec))) (body-specs object)))
        (move-attached-objects object))))
  world)

(defun pose-moved-p (before after position-tolerance angle-tolerance)
  "True when the cl-tf poses BEFORE and AFTER are farther apart than the tolerances."
  (or (> (cl-tf:pose-distance before after) position-tolerance)
      (> (cl-tf:angle-between-quaternions (cl-tf:orientation before) (cl-tf:orientation after))
         angle-tolerance)))

(defun stable-p (world objects &key (seconds 0.5d0) (position-tolerance 0.01d0)
                                    (angle-tolerance 0.05d0))
  "True when none of OBJECTS (an object or name, or a list of them) moves more
than POSITION-TOLERANCE (m) or turns more than ANGLE-TOLERANCE (rad) while
WORLD is simulated for SECONDS.  WORLD is put back as it was."
  (let* ((objects (mapcar (lambda (object) (find-object object world))
                          (if (listp objects) objects (list objects))))
         (before (mapcar #'pose objects)))
    (with-stored-world (world)
      (simulate world seconds)
      (notany (lambda (object pose)
                (pose-moved-p pose (pose object) position-tolerance angle-tolerance))
              objects before))))
