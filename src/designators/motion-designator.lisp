;;;; Motion designators: the atomic motions process modules carry out, grounded through the Prolog predicate motion-grounding.

(in-package #:cram-xform.designators)

;;; A motion designator, as (a motion (type navigating) (pose ?pose)), is
;;; grounded by the extendable Prolog predicate
;;;
;;;   (motion-grounding ?motion-designator (?process-function . ?arguments))
;;;
;;; whose clauses the robot layer adds, as the plans add action groundings.
;;; The robot layer specialises `exe:generic-perform' for motion designators;
;;; `reference' and `next-solution' walk the groundings as for actions.

(defclass motion-designator (designator)
  ((solutions :initform nil :reader motion-solutions
              :documentation "The lazy list of groundings, from the current one on."))
  (:documentation "A designator of an atomic motion, as (a motion (type navigating) (pose ?pose))."))

(register-designator-class :motion 'motion-designator)

(prolog:def-fact-group motion-designator-groundings (motion-grounding)
  ;; No grounding of its own: the robot layer adds its process modules'.
  (prolog:<- (motion-grounding ?designator ?grounding)
    (fail)))

(defmethod reference ((designator motion-designator))
  (if (effective designator)
      (designator-data designator)
      (let ((solutions (designator-groundings designator 'motion-grounding)))
        (unless solutions
          (grounding-error designator 'motion-grounding))
        (setf (slot-value designator 'solutions) solutions)
        (mark-effective designator (cut:lazy-car solutions)))))

(defmethod next-solution ((designator motion-designator))
  (next-grounded-designator designator))

(setf (documentation 'motion-solutions 'function)
      "The lazy list of the groundings of the motion designator DESIGNATOR
from its current one on, NIL before it is referenced.")
