;;;; The Lisp-side index of a task tree: its actions by type, location and object description, and its paths.

(in-package #:cram-xform.reasoning)

;;; The thesis' finding (3.1.4): filter the tree in Lisp and hand Prolog only
;;; the candidates.  Each task tree gets an index that lists its action nodes
;;; by action type, by (type . location description) and by (type . object
;;; description), each list in tree order (parents before children, children
;;; in order), so that answers come in the same order whether the tree is
;;; live or loaded from a trace.  It also finds the nodes of the paths it
;;; handed out (kept with each node's facts, see task-facts.lisp) by the
;;; path's identity (SXHASH looks only a few conses into a path, so that all
;;; paths that differ in a `:call n' deep inside would share one hash), and,
;;; for nodes with many children, the children by call number.
;;;
;;; A tree's index is made when its top-level plan starts its first run and
;;; kept current by an observer of the tree: a node added at the end of the
;;; tree order (as every node of a run is, in a tree growing by its first
;;; run) is simply appended.  Anything else (a later run, which may record
;;; new designators in old nodes; a node given other parameters, which may
;;; be another designator; a structural edit; a node added elsewhere) makes
;;; the index stale, and the next query rebuilds it with one walk over the
;;; tree.  Keeping it current through a later run instead (told of each
;;; node's parameters before and after they change, refiling the node when
;;; its designator's descriptions differ, inserting new nodes at their place
;;; in tree order) was measured: on a 10^5-node tree the later run took 25%
;;; longer, as long as it and the rebuild together, and a later run that no
;;; query follows (as a transformed plan's runs in an evaluation) would pay
;;; for it for nothing.  A tree that never ran here (a loaded trace) is
;;; indexed by the first query.  The index holds no reference to its tree,
;;; so that a tree nobody keeps goes away with its index.

(defconstant +child-table-threshold+ 32
  "From how many children on a node's children are found by path part through
a hash table rather than by walking its children list.")

(defun description-equal (description other)
  "True when the keys DESCRIPTION and OTHER, (type . description), are EQUAL."
  (equal description other))

(defun description-hash (description)
  "A hash of the key DESCRIPTION, (type . description), from all its atoms:
SXHASH looks only a few conses deep, where keys that differ only in a
location's name all hash alike."
  (let ((hash 0))
    (declare (type (unsigned-byte 62) hash))
    (labels ((mix (value)
               (setf hash (logand (+ (* hash 31) value) (1- (ash 1 62)))))
             (walk (part)
               (loop while (consp part)
                     do (walk (car part))
                        (setf part (cdr part)))
               (when part
                 (mix (sxhash part)))))
      (walk description))
    hash))

(sb-ext:define-hash-table-test description-equal description-hash)

(defstruct (task-tree-index (:constructor make-task-tree-index ()) (:copier nil))
  "The index of one task tree (see the file's comment).  VALID is false when
it must be rebuilt; SPINE lists (node . cell) from the last node in tree
order up to the root, CELL being the cons of the node's children list that
holds its last child (NIL when it has none)."
  (lock (sb-thread:make-mutex :name "task tree index"))
  (valid nil)
  (by-type (make-hash-table :test 'eq))
  (by-location (make-hash-table :test 'description-equal))
  (by-object (make-hash-table :test 'description-equal))
  (nodes-by-path (make-hash-table :test 'eq))
  (child-tables (make-hash-table :test 'eq))
  (spine '()))

(defvar *task-tree-indexes* (make-hash-table :test 'eq :weakness :key :synchronized t)
  "The index of each task tree that has one.")

(defun clear-task-tree-index (index)
  "Empty INDEX."
  (dolist (table (list (task-tree-index-by-type index) (task-tree-index-by-location index)
                       (task-tree-index-by-object index) (task-tree-index-nodes-by-path index)
                       (task-tree-index-child-tables index)))
    (clrhash table))
  (setf (task-tree-index-spine index) '()))

(defun add-to-bucket (table key node)
  "Append NODE to the list of KEY in TABLE."
  (vector-push-extend node (or (gethash key table)
                               (setf (gethash key table)
                                     (make-array 4 :adjustable t :fill-pointer 0)))))

(defun index-node (index node)
  "Enter NODE, the last node in tree order so far, into INDEX's lists."
  (let* ((designator (task-designator node))
         (type (and designator (designator-action-type designator))))
    (when type
      (add-to-bucket (task-tree-index-by-type index) type node)
      (let ((location (property-description designator :location)))
        (when location
          (add-to-bucket (task-tree-index-by-location index) (cons type location) node)))
      (let ((object (property-description designator :object)))
        (when object
          (add-to-bucket (task-tree-index-by-object index) (cons type object) node)))))
  (let ((parent (cpl:task-tree-node-parent node)))
    (when parent
      (let ((table (gethash parent (task-tree-index-child-tables index))))
        (when table
          (add-to-child-table table node))))))

(defun rebuild-task-tree-index (index tree)
  "Fill INDEX anew from TREE."
  (clear-task-tree-index index)
  (cpl:map-task-tree (lambda (node) (index-node index node)) tree)
  (setf (task-tree-index-spine index)
        (let ((spine '()))
          (loop for node = tree then (car (cdr (first spine)))
                for cell = (last (cpl:task-tree-node-children node))
                do (push (cons node cell) spine)
                while cell)
          spine)
        (task-tree-index-valid index) t)
  index)

(defun note-node-added (index node)
  "Take NODE, just added to the tree, into INDEX when it comes last in tree
order; otherwise make INDEX stale."
  (when (task-tree-index-valid index)
    (let ((parent (cpl:task-tree-node-parent node))
          (spine (task-tree-index-spine index)))
      (loop while (and spine (not (eq (car (first spine)) parent)))
            do (pop spine))
      (let* ((entry (first spine))
             (cell (cdr entry))
             (next-cell (if cell (cdr cell) (and parent (cpl:task-tree-node-children parent)))))
        (if (and entry (consp next-cell) (eq (car next-cell) node) (null (cdr next-cell))
                 (null (cpl:task-tree-node-children node)))
            (progn
              (setf (cdr entry) next-cell
                    (task-tree-index-spine index) (cons (cons node nil) spine))
              (index-node index node))
            (setf (task-tree-index-valid index) nil))))))

(defun note-task-tree-event (index event node)
  "Keep INDEX current on EVENT about NODE in its tree; the other events (a
status, a code replacement) do not concern it."
  (case event
    (:node-added
     (sb-thread:with-mutex ((task-tree-index-lock index))
       (note-node-added index node)))
    ((:run-started :parameters-changed :node-inserted :node-removed :node-moving :node-moved)
     (unless (and (eq event :run-started) (null (cpl:task-tree-node-children node)))
       (sb-thread:with-mutex ((task-tree-index-lock index))
         (setf (task-tree-index-valid index) nil))))))

(defun install-task-tree-index (tree)
  "Make an index for TREE and let an observer of TREE keep it current."
  (let ((index (make-task-tree-index)))
    (if (cpl:task-tree-node-children tree)
        (setf (task-tree-index-valid index) nil)
        (setf (task-tree-index-spine index) (list (cons tree nil))
              (task-tree-index-valid index) t))
    (cpl:add-task-tree-observer (lambda (event node)
                                  (if (eq event :tree-removed)
                                      (remhash node *task-tree-indexes*)
                                      (note-task-tree-event index event node)))
                                tree)
    (setf (gethash tree *task-tree-indexes*) index)))

(defun ensure-task-tree-index (tree)
  "The index of TREE, made (and its observer installed) when it has none."
  (or (gethash tree *task-tree-indexes*)
      (sb-ext:with-locked-hash-table (*task-tree-indexes*)
        (or (gethash tree *task-tree-indexes*)
            (install-task-tree-index tree)))))

(defun notice-task-tree-run (event node)
  "The global observer: index each task tree from the start of its first run
here on."
  (when (eq event :run-started)
    (ensure-task-tree-index node)))

(cpl:add-task-tree-observer 'notice-task-tree-run)

(defun task-tree-index (tree)
  "The index of the task tree TREE, made or rebuilt when it is missing or
stale.  Call it holding no index lock."
  (let ((index (ensure-task-tree-index tree)))
    (unless (task-tree-index-valid index)
      (sb-thread:with-mutex ((task-tree-index-lock index))
        (unless (task-tree-index-valid index)
          (rebuild-task-tree-index index tree))))
    index))

(defvar *last-index-lookup* nil
  "The latest query that asked for a tree's index, the tree and the index,
as a list: the goals of one query ask for the same index again and again.")

(defun query-task-tree-index (tree)
  "The index of TREE, as TASK-TREE-INDEX gives it, looked up once per query
when called from a running query's goals."
  (let ((query (prolog:running-query))
        (lookup *last-index-lookup*))
    (if (and query lookup (eq (first lookup) query) (eq (second lookup) tree))
        (third lookup)
        (let ((index (task-tree-index tree)))
          (when query
            (setf *last-index-lookup* (list query tree index)))
          index))))

(defun indexed-tasks (tree table key)
  "The nodes of KEY in the table of TREE's index that TABLE (an accessor of
the index) reads, a vector (possibly empty) the caller must not change."
  (let ((index (query-task-tree-index tree)))
    (sb-thread:with-mutex ((task-tree-index-lock index))
      (or (gethash key (funcall table index)) #()))))

(defun tasks-of-type (tree type)
  "The nodes of TREE that performed an action (or motion) of TYPE, in tree
order, as a vector the caller must not change."
  (indexed-tasks tree #'task-tree-index-by-type type))

(defun tasks-with-location (tree type location-description)
  "The nodes of TREE that performed an action of TYPE with a location of
LOCATION-DESCRIPTION, in tree order, as a vector the caller must not change."
  (indexed-tasks tree #'task-tree-index-by-location (cons type location-description)))

(defun tasks-with-object (tree type object-description)
  "The nodes of TREE that performed an action of TYPE on an object of
OBJECT-DESCRIPTION, in tree order, as a vector the caller must not change."
  (indexed-tasks tree #'task-tree-index-by-object (cons type object-description)))

;;; Paths.

(defun indexed-task-path (node)
  "The path of NODE, kept with its facts (the same list each time: callers
must not change it), by which its tree's index finds NODE again."
  (let ((facts (task-facts node)))
    (or (task-facts-path facts)
        (let ((path (cpl:task-tree-node-path node))
              (tree (cpl:task-tree-node-root node)))
          ;; A node removed from its tree has no path to keep.
          (if (null tree)
              path
              (let ((index (query-task-tree-index tree)))
                (sb-thread:with-mutex ((task-tree-index-lock index))
                  (setf (gethash path (task-tree-index-nodes-by-path index)) node))
                (setf (task-facts-path facts) path)))))))

(defun add-to-child-table (table child)
  "Enter CHILD into TABLE, its parent's children by call number, each entry
a list of (form . child)."
  (push (cons (cpl:task-tree-node-form child) child)
        (gethash (cpl:task-tree-node-call-number child) table)))

(defun child-by-path-part (index parent path-part)
  "The child of PARENT at PATH-PART, or NIL."
  (multiple-value-bind (form call-number) (cpl:parse-path-part path-part)
    (let ((children (cpl:task-tree-node-children parent)))
      (if (nthcdr +child-table-threshold+ children)
          (let ((table (or (gethash parent (task-tree-index-child-tables index))
                           (let ((table (make-hash-table :test 'eql)))
                             (dolist (child children)
                               (add-to-child-table table child))
                             (setf (gethash parent (task-tree-index-child-tables index)) table)))))
            (cdr (assoc form (gethash call-number table) :test #'equal)))
          (find-if (lambda (child)
                     (and (= (cpl:task-tree-node-call-number child) call-number)
                          (equal (cpl:task-tree-node-form child) form)))
                   children)))))

(defun task-at-path (tree path)
  "The node of TREE at PATH (read from right to left; NIL is the root), or NIL.
The top-level plan's part may be written `(name)', as the thesis does."
  (if (null path)
      tree
      (let ((index (query-task-tree-index tree))
            (path (cpl:canonical-task-path path)))
        (sb-thread:with-mutex ((task-tree-index-lock index))
          (let ((nodes-by-path (task-tree-index-nodes-by-path index)))
            (or (gethash path nodes-by-path)
                (let ((node tree))
                  (dolist (path-part (reverse path))
                    (setf node (child-by-path-part index node path-part))
                    (unless node
                      (return-from task-at-path nil)))
                  ;; A path handed out before the index was last rebuilt.
                  (let ((facts (cpl:task-tree-node-derived-data node)))
                    (when (and (task-facts-p facts) (eq (task-facts-path facts) path))
                      (setf (gethash path nodes-by-path) node)))
                  node)))))))
