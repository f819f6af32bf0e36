;;;; The goal check after a run: which objects stand, still and let go of, within tolerance of their targets.

(in-package #:cram-xform.scenarios)

(defparameter *goal-position-tolerance* 0.5d0
  "How far (m, in the plane) an object may stand from its target and still
reach its goal, unless the goal says otherwise.  Objects put down where the
plan was told stand within millimetres; the tolerance leaves room for plans a
rule changed, which may bring objects to the targets' area on a tray.")

(defparameter *goal-height-tolerance* 0.05d0
  "How far (m) above or below its target an object's frame may be: enough for
an object standing on a tray on the target surface, not for one on the
floor or on another object.")

(defparameter *goal-stability-seconds* 0.5d0
  "The seconds of physics through which objects must stand still.")

(defstruct (object-goal-result (:constructor make-object-goal-result
                                   (object target pose distance height-error stable-p held-p
                                    reached-p)))
  "How one object of a goal ended up: its name (OBJECT), its TARGET pose, its
POSE (NIL when it is gone), its planar DISTANCE and HEIGHT-ERROR from the
target, whether it stands still (STABLE-P), whether the robot holds it or
what it stands on (HELD-P), and whether it REACHED-P its goal."
  object target pose distance height-error stable-p held-p reached-p)

(defstruct (goal-check (:constructor make-goal-check (passed-p results)))
  "The goal check of a run: PASSED-P when every object reached its goal, and
the RESULTS, one `object-goal-result' per goal."
  passed-p results)

(setf (documentation 'object-goal-result-p 'function) "True for an `object-goal-result'."
      (documentation 'object-goal-result-object 'function) "The name of the object checked."
      (documentation 'object-goal-result-target 'function) "The pose the object had to reach."
      (documentation 'object-goal-result-pose 'function) "Where the object is, or NIL when it is gone."
      (documentation 'object-goal-result-distance 'function)
      "The planar distance (m) of the object from its target, NIL when it is gone."
      (documentation 'object-goal-result-height-error 'function)
      "How far (m) the object is above (positive) or below its target, NIL when it is gone."
      (documentation 'object-goal-result-stable-p 'function) "True when the object stood still when simulated."
      (documentation 'object-goal-result-held-p 'function)
      "True when the robot holds the object (or what it stands on)."
      (documentation 'object-goal-result-reached-p 'function) "True when the object reached its goal."
      (documentation 'goal-check-p 'function) "True for a `goal-check'."
      (documentation 'goal-check-passed-p 'function) "True when every object reached its goal."
      (documentation 'goal-check-results 'function) "The `object-goal-result' of each goal.")

(defun robot-holds-p (world object)
  "True when OBJECT follows the robot of WORLD, directly or through what it stands on."
  (let ((robot (btr:object world desig:*robot-name*)))
    (and robot
         (loop for attachment = (btr:object-attachment object)
                 then (btr:object-attachment (btr:attachment-parent attachment))
               while attachment
                 thereis (eq robot (btr:attachment-parent attachment))))))

(defun check-object-goal (world goal tolerance)
  "The `object-goal-result' of GOAL in WORLD, with the planar TOLERANCE
unless the goal has its own."
  (let ((object (btr:object world (goal-object goal)))
        (target (goal-target goal)))
    (if (null object)
        (make-object-goal-result (goal-object goal) target nil nil nil nil nil nil)
        (let* ((pose (btr:pose object))
               (origin (cl-tf:origin pose))
               (target-origin (cl-tf:origin target))
               (distance (sqrt (+ (expt (- (cl-tf:x origin) (cl-tf:x target-origin)) 2)
                                  (expt (- (cl-tf:y origin) (cl-tf:y target-origin)) 2))))
               (height-error (- (cl-tf:z origin) (cl-tf:z target-origin)))
               (held (robot-holds-p world object))
               (stable (btr:stable-p world object :seconds *goal-stability-seconds*)))
          (make-object-goal-result (goal-object goal) target pose distance height-error stable held
                                   (and stable (not held)
                                        (<= distance (or (goal-tolerance goal) tolerance))
                                        (<= (abs height-error) *goal-height-tolerance*)))))))

(defun check-goals (scenario &key (world btr:*current-bullet-world*)
                                  (tolerance *goal-position-tolerance*))
  "The `goal-check' of SCENARIO's goals in WORLD as it is: each object must
stand still, not held, within TOLERANCE (m, in the plane; a goal may have its
own) and `*goal-height-tolerance*' of its target.  WORLD is left as it is."
  (let ((results (mapcar (lambda (goal) (check-object-goal world goal tolerance))
                         (scenario-goals scenario))))
    (make-goal-check (every #'object-goal-result-reached-p results) results)))

(defun goal-check-failed-objects (goal-check)
  "The names of the objects that did not reach their goals in GOAL-CHECK."
  (mapcar #'object-goal-result-object
          (remove-if #'object-goal-result-reached-p (goal-check-results goal-check))))

(defmethod print-object ((check goal-check) stream)
  (print-unreadable-object (check stream :type t)
    (format stream "~:[failed~;passed~]~{ ~a~}" (goal-check-passed-p check)
            (mapcar (lambda (result)
                      (format nil "~(~a~):~:[no~;ok~]" (object-goal-result-object result)
                              (object-goal-result-reached-p result)))
                    (goal-check-results check)))))
