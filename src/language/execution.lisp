;;;; Running code as task tree nodes: frames, matching calls to nodes, statuses, times and failures.

(in-package #:cram-xform.language)

;;; How a call finds its node.  While a node runs, a frame (one per running
;;; node, never stored in the tree) counts the calls its code makes, per form:
;;; the k-th call of a form is matched to the child that the k-th call of
;;; that form made in earlier runs (its ordinal), exactly like CRAM's
;;; `:call n' matching, so that replacements attached to that child apply.
;;; A call with no such child gets a new one, placed after the child that ran
;;; last, so that the children list is in the order things ran.
;;;
;;; Structural edits make the tree, not the code, decide some children:
;;; - a child inserted (or moved in) by an edit runs from the tree with its
;;;   recorded parameters: those at the head of the children list when the
;;;   parent starts, the others right after the child before them succeeded,
;;;   and whatever is left when the parent's code returns;
;;; - a child the code would call that was removed or moved away leaves a
;;;   tombstone (its form and ordinal) in its parent: the call is skipped and
;;;   returns NIL.
;;; So the next run executes exactly the edited tree.
;;;
;;; A frame is fresh when its node had no children and no tombstones: then no
;;; call can match an old child, and children are appended without looking.

(defvar *current-frame* nil
  "The frame of the task tree node running in this thread, NIL outside
top-level plans.")

(defstruct (frame (:constructor make-frame (node tree fresh inserted))
                  (:copier nil)
                  (:predicate nil))
  "The execution state of one running node."
  (node nil)
  (tree nil)
  (fresh nil :type boolean)
  (inserted nil :type boolean)
  (counts '())
  (cursor nil)
  (inserted-done '()))

(defun node-frame (node tree)
  "A frame for running NODE of TREE."
  (let* ((children (task-tree-node-children node))
         (fresh (and (null children) (null (task-tree-node-tombstones node)))))
    (make-frame node tree fresh
                (and (not fresh) (some #'task-tree-node-inserted-p children) t))))

(defun current-task-tree-node ()
  "The task tree node running in this thread, NIL outside top-level plans."
  (let ((frame *current-frame*))
    (and frame (frame-node frame))))

(defun current-task-path ()
  "The path of the task tree node running in this thread."
  (let ((node (current-task-tree-node)))
    (and node (task-tree-node-path node))))

(define-condition task-not-executable (error)
  ((node :initarg :node :reader task-not-executable-node))
  (:documentation "A task tree node was to run but has no code function (a node
of a loaded trace, or one whose code was never recorded).")
  (:report (lambda (condition stream)
             (let ((node (task-not-executable-node condition)))
               (format stream "The task tree node at ~s has no code function to run~@[ (its code is ~s)~]."
                       (task-tree-node-path node)
                       (let ((code (task-tree-node-effective-code node)))
                         (and code (code-sexp code))))))))

(define-condition task-tree-busy (error)
  ((task-tree :initarg :task-tree :reader task-tree-busy-task-tree)
   (operation :initarg :operation :reader task-tree-busy-operation))
  (:documentation "A task tree was to be changed or run by the thread that is
running it.")
  (:report (lambda (condition stream)
             (format stream "Cannot ~a the task tree ~s: this thread is running it."
                     (task-tree-busy-operation condition)
                     (task-tree-name (task-tree-busy-task-tree condition))))))

;;; Stamping nodes.

(defun stamp-created (node)
  "Record now as NODE's creation time on both clocks."
  (setf (task-tree-node-%created-time node) (projection-time)
        (task-tree-node-%created-wall-time node) (wall-time)))

(defun set-status (tree node status)
  "Set NODE's status to STATUS and tell TREE's observers."
  (setf (task-tree-node-status node) status)
  (notify tree :status-changed node))

(defun reach-node (tree node)
  "Make NODE, reached by a run of TREE, a created node of this run, unless it
already is one."
  (let ((run (task-tree-run-count tree)))
    (unless (and (eq (task-tree-node-status node) :created)
                 (= (task-tree-node-run node) run))
      (setf (task-tree-node-run node) run
            (task-tree-node-result node) nil
            (task-tree-node-failure node) nil
            (task-tree-node-motions node) '())
      (stamp-created node)
      (set-status tree node :created))))

(defun start-node (tree node)
  "Mark NODE as running now."
  (reach-node tree node)
  (setf (task-tree-node-%started-time node) (projection-time)
        (task-tree-node-%started-wall-time node) (wall-time))
  (set-status tree node :running))

(defun end-node (tree node status)
  "Mark NODE as ended now with STATUS."
  (setf (task-tree-node-%ended-time node) (projection-time)
        (task-tree-node-%ended-wall-time node) (wall-time))
  (set-status tree node status))

(defun node-failed (tree node condition)
  "Record that CONDITION left NODE unhandled: NODE failed."
  (when (eq (task-tree-node-status node) :running)
    (setf (task-tree-node-failure node) condition)
    (end-node tree node :failed)))

(defun evaporate-node (tree node)
  "Mark NODE, which will not run to its end, as evaporated."
  (when (member (task-tree-node-status node) '(:created :running))
    (end-node tree node :evaporated)))

;;; Finding the child a call runs as.

(defun next-ordinal (frame form)
  "Count one more call of FORM in FRAME and return its number."
  (let* ((counts (frame-counts frame))
         (entry (or (assoc form counts :test #'eq) (assoc form counts :test #'equal))))
    (if entry
        (incf (the fixnum (cdr entry)))
        (progn (push (cons form 1) (frame-counts frame)) 1))))

(defun link-child-after-cursor (frame node)
  "Put NODE into FRAME's node's children after the child that ran last;
return its cell, the new cursor."
  (let* ((parent (frame-node frame))
         (cursor (frame-cursor frame))
         (cell (cons node (if cursor (cdr cursor) (task-tree-node-children parent)))))
    (if cursor
        (setf (cdr cursor) cell)
        (setf (task-tree-node-children parent) cell))
    (setf (frame-cursor frame) cell)))

(defun free-call-number (parent form wanted)
  "WANTED, or the next call number free among PARENT's children of FORM when
another child already has WANTED."
  (let ((highest 0) (taken nil))
    (declare (type fixnum highest))
    (dolist (child (task-tree-node-children parent))
      (when (form-equal (task-tree-node-form child) form)
        (let ((number (task-tree-node-call-number child)))
          (when (= number wanted) (setf taken t))
          (setf highest (max highest number)))))
    (if taken (1+ highest) wanted)))

(defun add-code-child (frame form ordinal call-number)
  "A new child of FRAME's node for the ORDINAL-th call of FORM; its cell.
The caller records its code and then tells the observers."
  (let* ((tree (frame-tree frame))
         (node (%make-task-tree-node :form form :call-number call-number :ordinal ordinal
                                     :parent (frame-node frame)
                                     :run (task-tree-run-count tree))))
    (stamp-created node)
    (link-child-after-cursor frame node)))

(declaim (inline code-child-p))
(defun code-child-p (node form ordinal)
  "True when NODE is the child the ORDINAL-th call of FORM runs as."
  (and (= (task-tree-node-ordinal node) ordinal)
       (not (task-tree-node-inserted-p node))
       (form-equal (task-tree-node-form node) form)))

(defun find-code-child-cell (frame form ordinal)
  "The cell of the child the ORDINAL-th call of FORM ran as before, looking
first right after the cursor, where it is when things run as they did."
  (let* ((parent (frame-node frame))
         (cursor (frame-cursor frame))
         (next (if cursor (cdr cursor) (task-tree-node-children parent))))
    (if (and next (code-child-p (car next) form ordinal))
        next
        (loop for cell on (task-tree-node-children parent)
              when (code-child-p (car cell) form ordinal)
                return cell))))

(defun tombstoned-p (parent form ordinal)
  "True when the ORDINAL-th call of FORM in PARENT was removed or moved away."
  (loop for (tombstone-form . tombstone-ordinal) in (task-tree-node-tombstones parent)
        thereis (and (= ordinal tombstone-ordinal) (form-equal form tombstone-form))))

(defun record-code (node sexp function parameters &optional task-tree)
  "Record SEXP, FUNCTION and PARAMETERS as NODE's original code.  With
TASK-TREE, NODE was part of it before: its observers hear of parameters that
changed."
  (let ((code (task-tree-node-code node)))
    (if code
        (setf (code-sexp code) sexp
              (code-function code) function)
        (setf (task-tree-node-code node) (make-code :sexp sexp :function function)))
    (if task-tree
        (change-task-tree-node-parameters node parameters task-tree)
        (setf (code-parameters (task-tree-node-code node)) parameters))))

(defun frame-child-cell (frame form sexp function parameters)
  "The cell of the child the next call of FORM in FRAME runs as, its code
recorded as SEXP, FUNCTION and PARAMETERS, or NIL when that call was removed
from the tree.  A new child is told to the observers once its code is
recorded."
  (let* ((ordinal (next-ordinal frame form))
         (parent (frame-node frame))
         (old-cell (and (not (frame-fresh frame))
                        (find-code-child-cell frame form ordinal))))
    (cond (old-cell
           (setf (frame-cursor frame) old-cell)
           (record-code (car old-cell) sexp function parameters (frame-tree frame))
           old-cell)
          ((and (not (frame-fresh frame)) (tombstoned-p parent form ordinal))
           nil)
          (t
           (let ((cell (add-code-child frame form ordinal
                                       (if (frame-fresh frame)
                                           ordinal
                                           (free-call-number parent form ordinal)))))
             (record-code (car cell) sexp function parameters)
             (notify (frame-tree frame) :node-added (car cell))
             cell)))))

;;; Running nodes.

(defun execute-node (frame node parameters)
  "Run NODE, a child of FRAME's node, on PARAMETERS: its newest code
replacement if it has one, else its code.  Returns what the code returns."
  (let* ((tree (frame-tree frame))
         (code (task-tree-node-effective-code node))
         (function (and code (code-function code))))
    (unless function
      (error 'task-not-executable :node node))
    (unless (eq code (task-tree-node-code node))
      (setf (code-parameters code) parameters))
    (start-node tree node)
    (let ((child-frame (node-frame node tree))
          (finished nil))
      (unwind-protect
           (handler-bind (((or error plan-failure)
                            (lambda (condition) (node-failed tree node condition))))
             (let ((values (let ((*current-frame* child-frame))
                             (when (frame-inserted child-frame)
                               (run-leading-inserted child-frame))
                             (let ((values (multiple-value-list (apply function parameters))))
                               (when (frame-inserted child-frame)
                                 (run-remaining-inserted child-frame))
                               values))))
               (setf (task-tree-node-result node) (first values)
                     (task-tree-node-failure node) nil)
               (end-node tree node :succeeded)
               (setf finished t)
               (values-list values)))
        (unless finished
          (evaporate-node tree node))))))

(defun run-code-child (frame cell)
  "Run the child in CELL, which FRAME's code called, on the parameters its
code records; then the inserted children that follow it."
  (let ((node (car cell)))
    (multiple-value-prog1 (execute-node frame node (task-tree-node-parameters node))
      (when (frame-inserted frame)
        (run-inserted-after frame cell)))))

(defun call-as-task (form sexp function parameters)
  "Call FUNCTION on PARAMETERS as a task tree node of FORM (its path part
without `:call n') whose code is described by SEXP.  Outside top-level plans,
just call FUNCTION.  A call removed from the tree by an edit returns NIL."
  (let ((frame *current-frame*))
    (if (null frame)
        (apply function parameters)
        (let ((cell (frame-child-cell frame form sexp function parameters)))
          (when cell
            (run-code-child frame cell))))))

;;; Children that run from the tree.

(defun run-inserted-node (frame cell)
  "Run the inserted child in CELL of FRAME's node with its recorded parameters."
  (let ((node (car cell)))
    (push node (frame-inserted-done frame))
    (setf (frame-cursor frame) cell)
    (execute-node frame node (task-tree-node-parameters node))))

(defun inserted-pending-p (frame node)
  "True when NODE is an inserted child FRAME has not run yet."
  (and (task-tree-node-inserted-p node)
       (not (member node (frame-inserted-done frame) :test #'eq))))

(defun run-leading-inserted (frame)
  "Run the inserted children at the head of FRAME's node's children."
  (loop for cell on (task-tree-node-children (frame-node frame))
        while (task-tree-node-inserted-p (car cell))
        when (inserted-pending-p frame (car cell))
          do (run-inserted-node frame cell)))

(defun run-inserted-after (frame cell)
  "Run the inserted children that directly follow CELL."
  (loop for next on (cdr cell)
        while (task-tree-node-inserted-p (car next))
        when (inserted-pending-p frame (car next))
          do (run-inserted-node frame next)))

(defun run-remaining-inserted (frame)
  "Run the inserted children of FRAME's node that have not run yet, in order."
  (loop for cell on (task-tree-node-children (frame-node frame))
        when (inserted-pending-p frame (car cell))
          do (run-inserted-node frame cell)))

;;; Motions.

(defun attach-motion (motion &optional (node (current-task-tree-node)))
  "Append MOTION, opaque to this layer, to the motions of NODE (by default the
node running in this thread).  Returns MOTION; outside a top-level plan,
there is no node and nothing is recorded."
  (when node
    (setf (task-tree-node-motions node)
          (nconc (task-tree-node-motions node) (list motion))))
  motion)
