;;;; Prolog predicates over the actions of task trees, fed with candidates by the Lisp-side index.

(in-package #:cram-xform.reasoning)

;;; task-specific-action and the predicates built on it take their
;;; candidates from the tree's index: the nodes of the action type asked for,
;;; or, when the subtree asked about is smaller than that list, the subtree
;;; itself.  The pair-finding predicates (same location, same object, nearby
;;; targets) take the second task of a pair from the index as well, given
;;; the first, so that a query enumerating pairs visits the pairs that match,
;;; not every pair of tasks.

(defun subtree-smaller-p (root limit)
  "True when the subtree of ROOT has fewer than LIMIT nodes (counting stops
at LIMIT)."
  (let ((walker (subtree-walker root))
        (count 0))
    (loop
      (unless (nth-value 1 (funcall walker))
        (return t))
      (when (>= (incf count) limit)
        (return nil)))))

(defun whole-tree-p (root tree)
  "True when every action node of TREE is under (or at) ROOT: ROOT is TREE,
or the node of its top-level plan."
  (or (eq root tree)
      (and (eq (cpl:task-tree-node-parent root) tree)
           (null (rest (cpl:task-tree-node-children tree))))))

(defun action-solutions (tree root type function)
  "A generator calling FUNCTION on the candidates for an action of TYPE (a
keyword, or NIL for any) under ROOT, a node of TREE, in tree order."
  (let ((bucket (and type (tasks-of-type tree type))))
    (cond ((null type)
           (prolog:candidate-solutions (subtree-walker root) function))
          ((whole-tree-p root tree)
           (prolog:vector-solutions bucket function :end (length bucket)))
          ((subtree-smaller-p root (length bucket))
           (prolog:candidate-solutions (subtree-walker root)
                                       (lambda (node)
                                         (and (eq (task-action-type node) type)
                                              (funcall function node)))))
          (t
           (prolog:vector-solutions bucket
                                    (lambda (node)
                                      (and (cpl:task-tree-node-ancestor-p root node)
                                           (funcall function node)))
                                    :end (length bucket))))))

(defstruct (subtree-lookup (:constructor make-subtree-lookup (machine top-level path tree root))
                           (:copier nil))
  "The subtree a query's goal named last: the query's MACHINE (the prover's
state of one query), the TOP-LEVEL and PATH terms, the TREE and ROOT found."
  machine top-level path tree root)

(defvar *last-subtree-lookup* nil
  "The subtree-lookup of the latest goal that named a subtree.  A query asks
for the same subtree again and again (task-transporting-action with the
same top-level name and path for every candidate), so finding it once per
query is enough; another query never shares the entry.  It keeps the last
query's tree alive until the next lookup.")

(defun subtree-root (top-level path)
  "The task tree that TOP-LEVEL names and its node at PATH (two values), or NIL."
  (let ((lookup *last-subtree-lookup*)
        (machine (prolog:running-query)))
    (if (and lookup
             (eq (subtree-lookup-machine lookup) machine)
             (eq (subtree-lookup-top-level lookup) top-level)
             (eq (subtree-lookup-path lookup) path))
        (values (subtree-lookup-tree lookup) (subtree-lookup-root lookup))
        (let* ((tree (and (bound-p top-level) (find-task-tree top-level)))
               (root (and tree (bound-p path) (task-at-path tree (prolog:term-pattern path)))))
          (when root
            ;; A path holding variables may mean another path once they are
            ;; bound: only ground ones are remembered.
            (when (prolog:ground-term-p path)
              (setf *last-subtree-lookup* (make-subtree-lookup machine top-level path tree root)))
            (values tree root))))))

(defun specific-action (top-level path type task designator)
  "The solutions of (task-specific-action TOP-LEVEL PATH TYPE TASK DESIGNATOR)."
  (multiple-value-bind (tree root) (subtree-root top-level path)
    (cond ((null tree) nil)
          ((node-p task)
           (let* ((facts (task-facts task))
                  (task-designator (task-facts-designator facts)))
             (and task-designator
                  (cpl:task-tree-node-ancestor-p root task)
                  (prolog:unify-terms type (task-facts-action-type facts))
                  (prolog:unify-terms designator task-designator))))
          ((bound-p task) nil)
          ((and (bound-p type) (not (symbolp type))) nil)
          (t
           (action-solutions tree root (and (bound-p type) type)
                             (lambda (node)
                               (let* ((node-designator (task-designator node))
                                      (node-type (and node-designator
                                                      (designator-action-type node-designator))))
                                 (and node-type
                                      (prolog:unify-terms type node-type)
                                      (prolog:unify-terms task node)
                                      (prolog:unify-terms designator node-designator)))))))))

(prolog:def-prolog-primitive task-specific-action (top-level path type task designator)
  "TASK is a perform goal node under (or at) PATH in the tree of TOP-LEVEL
whose designator DESIGNATOR is of the action type TYPE, in tree order."
  (specific-action top-level path type task designator))

(defmacro define-action-predicate (name type)
  "Define (NAME ?top-level ?path ?task ?designator) as task-specific-action
for the action type TYPE."
  `(prolog:def-prolog-primitive ,name (top-level path task designator)
     ,(format nil "TASK is a ~(~a~) action under PATH in the tree of TOP-LEVEL, performed with DESIGNATOR." type)
     (specific-action top-level path ,type task designator)))

(define-action-predicate task-transporting-action :transporting)
(define-action-predicate task-fetching-action :fetching)
(define-action-predicate task-delivering-action :delivering)
(define-action-predicate task-navigating-action :navigating)
(define-action-predicate task-searching-action :searching)
(define-action-predicate task-picking-up-action :picking-up)
(define-action-predicate task-placing-action :placing)

(prolog:def-prolog-primitive perform-task (top-level path task)
  "TASK is a perform goal node under (or at) PATH in the tree of TOP-LEVEL."
  (multiple-value-bind (tree root) (subtree-root top-level path)
    (cond ((null tree) nil)
          ((node-p task) (and (exe:perform-node-p task) (cpl:task-tree-node-ancestor-p root task)))
          ((bound-p task) nil)
          (t (prolog:candidate-solutions (subtree-walker root)
                                         (lambda (node)
                                           (and (exe:perform-node-p node)
                                                (prolog:unify-terms task node))))))))

(prolog:def-prolog-primitive task-type (task type)
  "TYPE is the type of the action TASK performed."
  (and (node-p task)
       (let ((task-type (task-facts-action-type (task-facts task))))
         (and task-type (prolog:unify-terms type task-type)))))

;;; Pairs of tasks.

(defun matching-pair (task other describe candidates)
  "The solutions of a predicate relating TASK and OTHER when the DESCRIBE of
both (a function of a node) is equal and not NIL; given one, the other is
taken from CANDIDATES (a function of the tree, the given node's action type
and its description, returning a vector)."
  (flet ((other-of (given unknown)
           (let ((description (funcall describe given))
                 (tree (cpl:task-tree-node-root given)))
             (and description tree
                  (let ((bucket (funcall candidates tree (task-facts-action-type (task-facts given)) description)))
                    (prolog:vector-solutions bucket
                                             (lambda (node) (prolog:unify-terms unknown node))
                                             :end (length bucket)))))))
    (cond ((and (node-p task) (node-p other))
           (let ((description (funcall describe task)))
             (and description (equal description (funcall describe other)))))
          ((and (node-p task) (prolog:unbound-variable-p other)) (other-of task other))
          ((and (node-p other) (prolog:unbound-variable-p task)) (other-of other task)))))

(prolog:def-prolog-primitive task-location-description-equal (task other)
  "The actions of TASK and OTHER took their objects from locations of equal
descriptions.  Given one of them, the other is one of the same action type."
  (matching-pair task other #'task-location-description #'tasks-with-location))

(prolog:def-prolog-primitive task-object-description-equal (task other)
  "The actions of TASK and OTHER acted on objects of equal descriptions.
Given one of them, the other is one of the same action type."
  (matching-pair task other #'task-object-description #'tasks-with-object))

(defun poses-within-p (pose other-pose threshold)
  "True when POSE and OTHER-POSE are at most THRESHOLD metres apart in the
plane: locations are compared as places on a table, whatever the heights of
the objects standing there."
  (and pose other-pose
       (let ((origin (cl-tf:origin pose))
             (other-origin (cl-tf:origin other-pose)))
         (<= (sqrt (+ (expt (- (cl-tf:x origin) (cl-tf:x other-origin)) 2)
                      (expt (- (cl-tf:y origin) (cl-tf:y other-origin)) 2)))
             threshold))))

(defun nearby-pair (task other threshold pose-of)
  "The solutions of a predicate relating TASK and OTHER when the poses
POSE-OF gives them are within THRESHOLD; given one, the other is one of the
tasks of the same action type in its tree."
  (flet ((other-of (given unknown)
           (let ((pose (funcall pose-of given))
                 (tree (cpl:task-tree-node-root given))
                 (type (task-facts-action-type (task-facts given))))
             (and pose tree type
                  (let ((bucket (tasks-of-type tree type)))
                    (prolog:vector-solutions bucket
                                             (lambda (node)
                                               (and (poses-within-p pose (funcall pose-of node) threshold)
                                                    (prolog:unify-terms unknown node)))
                                             :end (length bucket)))))))
    (cond ((not (realp threshold)) nil)
          ((and (node-p task) (node-p other))
           (poses-within-p (funcall pose-of task) (funcall pose-of other) threshold))
          ((and (node-p task) (prolog:unbound-variable-p other)) (other-of task other))
          ((and (node-p other) (prolog:unbound-variable-p task)) (other-of other task)))))

(prolog:def-prolog-primitive task-targets-nearby (task other threshold)
  "The targets of the actions of TASK and OTHER are at most THRESHOLD metres
apart in the plane.  Given one of them, the other is one of the same action type."
  (nearby-pair task other threshold #'task-target-pose))

(prolog:def-prolog-primitive task-nearby (task other threshold property)
  "The poses of the PROPERTY (a keyword such as :location) of the designators
of TASK and OTHER are at most THRESHOLD metres apart in the plane.  Given
one of them, the other is one of the same action type."
  (and (symbolp property)
       (nearby-pair task other threshold (lambda (node) (task-property-pose node property)))))

(prolog:def-prolog-primitive location-distance-threshold (threshold)
  "THRESHOLD is the distance within which locations count as nearby,
*location-distance-threshold*."
  (prolog:unify-terms threshold *location-distance-threshold*))
