;;;; Prolog predicates the rules' queries use beyond the reasoning layer's: untransformed tasks, execution order, equal properties.

(in-package #:cram-xform.transformation)

;;; without-transformation is the thesis' without-replacement widened to
;;; structural edits: a rule may change a task by moving or inserting nodes
;;; below it, which leaves it no code replacement, and a task changed once
;;; must not be taken by a rule again (thesis section 3.1.4: that "could lead
;;; to an unstable state of the plan").

(defun node-p (term)
  "True when TERM is a task tree node."
  (cpl:task-tree-node-p term))

(defun subtree-untouched-p (node)
  "True when no node of NODE's subtree has a code replacement, was placed by
an edit, lost a call to an edit (removed or moved away, by a rule or not), or
was changed by an applied rule."
  (cpl:map-task-tree (lambda (each)
                       (when (or (cpl:task-tree-node-code-replacements each)
                                 (cpl:task-tree-node-inserted-p each)
                                 (cpl:task-tree-node-tombstones each)
                                 (transformed-task-p each))
                         (return-from subtree-untouched-p nil)))
                     node)
  t)

(prolog:def-prolog-primitive without-transformation (task)
  "TASK is as its plan ran it: it was reached by its tree's latest run, and
neither it nor a node below it has a code replacement, was placed by an
edit, lost a call to an edit (removed or moved away), or was changed by an
applied rule."
  (and (node-p task)
       (not (cpl:task-tree-p task))
       (not (cpl:stale-task-tree-node-p task))
       (subtree-untouched-p task)))

(defun branch-order (node other)
  "Whether NODE runs before OTHER in their tree: :before, :after, or NIL when
one is the other or holds it, or they are in different trees."
  (let ((node-line (reverse (cons node (ancestors node))))
        (other-line (reverse (cons other (ancestors other)))))
    (loop for (node-step . node-rest) on node-line
          for (other-step . other-rest) on other-line
          unless (eq node-step other-step)
            do (let ((children (cpl:task-tree-node-children (cpl:task-tree-node-parent node-step))))
                 (return (if (< (position node-step children) (position other-step children))
                             :before
                             :after)))
          when (or (null node-rest) (null other-rest))
            do (return nil))))

(defun ancestors (node)
  "The ancestors of NODE, its parent first."
  (loop for ancestor = (cpl:task-tree-node-parent node) then (cpl:task-tree-node-parent ancestor)
        while ancestor
        collect ancestor))

(prolog:def-prolog-primitive task-precedes (task later)
  "TASK runs before LATER, and neither holds the other: at the first node
where their lines from the root part, TASK's branch comes earlier among the
children, which are in the order they run.  Both must be bound."
  (and (node-p task) (node-p later)
       (let ((tree (cpl:task-tree-node-root task)))
         (and tree (eq tree (cpl:task-tree-node-root later))))
       (eq (branch-order task later) :before)))

(defun next-action-of-type (task type)
  "The first action node of TYPE that runs after TASK and its subtree, or
NIL.  The tree's index lists the actions of a type in tree order, which is
the order they run in: those that come after TASK's subtree are the end of
that list, so a binary search finds the first of them."
  (let* ((tree (cpl:task-tree-node-root task))
         (candidates (and tree (cram-xform.reasoning:tasks-of-type tree type)))
         (low 0)
         (high (length candidates)))
    (loop while (< low high)
          do (let ((middle (floor (+ low high) 2)))
               (if (eq (branch-order task (aref candidates middle)) :before)
                   (setf high middle)
                   (setf low (1+ middle)))))
    (and candidates (< low (length candidates)) (aref candidates low))))

(prolog:def-prolog-primitive task-next-action (task type next)
  "NEXT is the first action of TYPE (a keyword such as :fetching) that runs
after TASK and everything below it.  TASK and TYPE must be bound."
  (and (node-p task) (not (cpl:task-tree-p task)) (keywordp type)
       (let ((found (next-action-of-type task type)))
         (and found (prolog:unify-terms next found)))))

(defun designator-property-description (node key)
  "The description of the value of the property KEY of the designator NODE
performed: the value's properties when it is a designator, else the value;
NIL when NODE performed no designator or it has no such property."
  (let ((designator (cram-xform.reasoning:task-designator node)))
    (and designator
         (let ((value (desig:desig-prop-value designator key)))
           (if (desig:designator-p value) (desig:properties value) value)))))

(prolog:def-prolog-primitive task-property-description-equal (task other key)
  "The designators TASK and OTHER performed have values of equal
descriptions (compared with EQUAL) for the property KEY, a keyword such as
:container.  All three must be bound."
  (and (node-p task) (node-p other) (keywordp key)
       (let ((description (designator-property-description task key)))
         (and description (equal description (designator-property-description other key))))))
