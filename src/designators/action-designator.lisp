;;;; Action designators: grounded to plans through the Prolog predicate action-grounding, and performed.

(in-package #:cram-xform.designators)

;;; An action designator is grounded by the Prolog predicate
;;;
;;;   (action-grounding ?action-designator (?plan-function . ?arguments))
;;;
;;; whose clauses the plans layer (or a user) adds in fact groups of its own,
;;; since action-grounding is extendable:
;;;
;;;   (prolog:def-fact-group my-actions (desig:action-grounding)
;;;     (prolog:<- (desig:action-grounding ?designator (my-plan ?object))
;;;       (desig:desig-prop ?designator (:type :my-action))
;;;       (desig:desig-prop ?designator (:object ?object))))
;;;
;;; `reference' gives the first grounding, `next-solution' a designator
;;; equated to this one with the next.  `exe:perform' of an action designator
;;; references it, records it (now resolved: effective, its grounding as its
;;; data, its timestamp) as the parameter of its goal node, and applies the
;;; plan function to the arguments.

(defclass action-designator (designator)
  ((solutions :initform nil :reader action-solutions
              :documentation "The lazy list of groundings, from the current one on."))
  (:documentation "A designator of an action, as (an action (type fetching) (object ?obj))."))

(register-designator-class :action 'action-designator)

(prolog:def-fact-group action-designator-groundings (action-grounding)
  ;; No grounding of its own: the plans add theirs.
  (prolog:<- (action-grounding ?designator ?grounding)
    (fail)))

(defun grounding-p (grounding)
  "True when GROUNDING is a list (plan-function . arguments) with a function
or a symbol naming one first."
  (and (consp grounding) (alexandria:proper-list-p grounding)
       (or (functionp (first grounding))
           (and (symbolp (first grounding)) (not (cut:is-var (first grounding)))
                (first grounding)))))

(defun designator-groundings (designator predicate)
  "The lazy list of the groundings the Prolog PREDICATE (a symbol: called as
(PREDICATE designator ?grounding)) gives DESIGNATOR, those that are not
(plan-function . arguments) left out."
  (cut:lazy-mapcan (lambda (bindings)
                     (let ((grounding (cut:substitute-vars '?grounding bindings)))
                       (and (grounding-p grounding) (list grounding))))
                   (prolog:prolog `(,predicate ,designator ?grounding))))

(defun grounding-error (designator predicate)
  "Signal the `designator-error' of DESIGNATOR having no PREDICATE grounding."
  (error 'designator-error
         :designator designator
         :description (format nil "No ~(~a~) grounds the ~(~a~) designator of type ~s"
                              predicate (designator-type designator)
                              (desig-prop-value designator :type))))

(defmethod reference ((designator action-designator))
  (if (effective designator)
      (designator-data designator)
      (let ((solutions (designator-groundings designator 'action-grounding)))
        (unless solutions
          (grounding-error designator 'action-grounding))
        (setf (slot-value designator 'solutions) solutions)
        (mark-effective designator (cut:lazy-car solutions)))))

(defun next-grounded-designator (designator)
  "The designator equated to the grounded DESIGNATOR (action or motion) with
its next grounding, or NIL when it has no other."
  (reference designator)
  (or (successor designator)
      (let ((rest (cut:lazy-cdr (slot-value designator 'solutions))))
        (when rest
          (let ((next (make-designator (class-of designator) (description designator)
                                       :quantifier (quantifier designator))))
            (setf (slot-value next 'solutions) rest)
            (mark-effective next (cut:lazy-car rest))
            (equate designator next))))))

(defmethod next-solution ((designator action-designator))
  (next-grounded-designator designator))

(defun perform-grounding (designator grounding)
  "Record DESIGNATOR, referenced, as the parameter of the running perform
goal node (when there is one) and apply GROUNDING's plan function to its
arguments."
  (let ((node (cpl:current-task-tree-node)))
    (when (and node (exe:perform-node-p node))
      (setf (cpl:task-tree-node-parameters node) (list designator))))
  (apply (first grounding) (rest grounding)))

(defmethod exe:generic-perform ((designator action-designator))
  (perform-grounding designator (reference designator)))

(setf (documentation 'action-solutions 'function)
      "The lazy list of the groundings of the action designator DESIGNATOR
from its current one on, NIL before it is referenced.")
