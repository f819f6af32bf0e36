;;;; The environment-rule (thesis Figure 3.10): transports from one container open it once before the first fetch and close it once after the last.

(in-package #:cram-xform.transformation)

;;; Applicability and input schema (thesis section 3.1.4): every
;;; transporting-from-container action, not transformed yet, that has
;;; another one from a container of the same description, with the paths of
;;; its accessing-container and closing-container actions.  All solutions
;;; are the input schema.  The thesis told containers apart by the distance
;;; of the transports' locations; the container designators say which
;;; container it is, so the rule compares their descriptions.
;;;
;;; The transformation takes the transports from the container of the first
;;; solution, in the order they run, and removes (structural edits) the
;;; first one's closing, the last one's accessing and both from those in
;;; between: the robot opens the container before the first fetch, leaves it
;;; open, and closes it after the last fetch, before the last delivery.  A
;;; removed node's call is skipped; fetching finds its own way to the
;;; object, so nothing else is needed.  Another container is another
;;; application.

(prolog:def-fact-group environment-rule-predicates ()
  (prolog:<- (task-transporting-from-container ?transport-path ?accessing-path ?closing-path)
    (top-level-name ?top-level-name)
    (top-level-path ?path)
    (task-specific-action ?top-level-name ?path :transporting-from-container ?transport ?_)
    (without-transformation ?transport)
    (once (and (task-specific-action ?top-level-name ?path :transporting-from-container ?other ?_)
               (not (== ?transport ?other))
               (without-transformation ?other)
               (task-property-description-equal ?transport ?other :container)))
    (subtask ?transport ?access)
    (task-type ?access :accessing-container)
    (subtask ?transport ?closing)
    (task-type ?closing :closing-container)
    (task-full-path ?transport ?transport-path)
    (task-full-path ?access ?accessing-path)
    (task-full-path ?closing ?closing-path)))

(defun environment-rule (input-schema top-level-name)
  "The environment-rule: of the solutions of INPUT-SCHEMA, which give the
paths of a transport, its accessing and its closing (the arguments of
task-transporting-from-container), take those whose container is the
first one's and, in the order they run, remove the closing of the first, the
accessing of the last and both of those in between from the task tree of
TOP-LEVEL-NAME.  Returns the removed nodes."
  (let* ((solutions (mapcar (lambda (bindings)
                              (mapcar (lambda (path) (schema-node top-level-name path))
                                      (query-arguments 'environment-rule bindings)))
                            (cut:force-ll input-schema)))
         (container (designator-property-description (first (first solutions)) :container))
         (group (remove-duplicates
                 (remove-if-not (lambda (solution)
                                  (equal container
                                         (designator-property-description (first solution) :container)))
                                solutions)
                 :key #'first))
         (transports (in-execution-order (mapcar #'first group)))
         (removed '()))
    (flet ((remove-node (node)
             (cpl:remove-task-node node)
             (push node removed)))
      (loop for (transport . more) on transports
            for index from 0
            for (nil accessing closing) = (find transport group :key #'first)
            do (when (plusp index) (remove-node accessing))
               (when more (remove-node closing))))
    (nreverse removed)))

(register-transformation-rule environment-rule
                              '(task-transporting-from-container ?transport ?accessing ?closing))
