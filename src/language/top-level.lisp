;;;; Top-level plans: the named task trees, running a tree, top-level and def-top-level-cram-function.

(in-package #:cram-xform.language)

(defvar *top-level-task-trees* (make-hash-table :test 'eq :synchronized t)
  "The task tree of each named top-level plan, by the plan's name.")

(defmacro with-fresh-task-trees (() &body body)
  "Run BODY with a registry of named task trees of its own, empty at first:
the top-level plans BODY runs in this thread get trees nobody else sees, so
that, for instance, evaluation workers in several threads can run the same
top-level plan at once.  Threads BODY starts do not inherit the registry."
  `(let ((*top-level-task-trees* (make-hash-table :test 'eq :synchronized t)))
     ,@body))

(defun get-top-level-task-tree (name)
  "The task tree of the top-level plan NAME (a symbol), made empty the first
time it is asked for."
  (check-type name symbol)
  (sb-ext:with-locked-hash-table (*top-level-task-trees*)
    (or (gethash name *top-level-task-trees*)
        (setf (gethash name *top-level-task-trees*) (make-task-tree :name name)))))

(defun remove-top-level-task-tree (name)
  "Forget the task tree of the top-level plan NAME; its next run starts a new
tree.  Returns true when there was one."
  (check-type name symbol)
  (let ((tree (sb-ext:with-locked-hash-table (*top-level-task-trees*)
                (prog1 (gethash name *top-level-task-trees*)
                  (remhash name *top-level-task-trees*)))))
    (when tree
      (notify tree :tree-removed tree)
      t)))

(defun register-top-level-task-tree (name task-tree)
  "Make TASK-TREE (for instance a loaded trace) the task tree of the top-level
plan NAME, replacing the one it had.  Returns TASK-TREE."
  (check-type name symbol)
  (check-type task-tree task-tree)
  (setf (task-tree-name task-tree) name)
  (setf (gethash name *top-level-task-trees*) task-tree))

(defun top-level-task-tree-names ()
  "The names of the top-level plans that have task trees."
  (sb-ext:with-locked-hash-table (*top-level-task-trees*)
    (loop for name being the hash-keys of *top-level-task-trees* collect name)))

(defmacro with-task-tree-lock ((task-tree operation) &body body)
  "Run BODY holding TASK-TREE's lock, waiting for a run in another thread to
end; signal `task-tree-busy' when this thread is running TASK-TREE, as
OPERATION (a verb phrase for the message) would then break the run."
  (alexandria:once-only (task-tree)
    `(progn
       (when (eq (task-tree-running-thread ,task-tree) sb-thread:*current-thread*)
         (error 'task-tree-busy :task-tree ,task-tree :operation ,operation))
       (sb-thread:with-mutex ((task-tree-lock ,task-tree))
         ,@body))))

(define-condition nested-top-level (error)
  ((name :initarg :name :reader nested-top-level-name))
  (:documentation "A top-level plan was started inside another one.")
  (:report (lambda (condition stream)
             (format stream "The top-level plan ~s was started inside the top-level plan ~s; top-level plans cannot be nested."
                     (nested-top-level-name condition)
                     (let ((frame *current-frame*))
                       (and frame (task-tree-name (frame-tree frame))))))))

(defun call-with-task-tree-run (task-tree function &key (new-run t))
  "Call FUNCTION as a run of TASK-TREE in this thread: holding its lock,
with the root's frame current.  A NEW-RUN counts as the tree's next run, which
makes every node it does not reach stale.  Returns FUNCTION's values."
  (when *current-frame*
    (error 'nested-top-level :name (task-tree-name task-tree)))
  (with-task-tree-lock (task-tree "run")
    (setf (task-tree-running-thread task-tree) sb-thread:*current-thread*)
    (let ((finished nil))
      (unwind-protect
           (progn
             (when new-run
               (let ((run (incf (task-tree-run-count task-tree))))
                 (setf (task-tree-node-run task-tree) run
                       (task-tree-node-failure task-tree) nil
                       (task-tree-node-result task-tree) nil)
                 (stamp-created task-tree)
                 (setf (task-tree-node-%started-time task-tree) (task-tree-node-%created-time task-tree)
                       (task-tree-node-%started-wall-time task-tree) (task-tree-node-%created-wall-time task-tree)
                       (task-tree-node-status task-tree) :running)
                 (notify task-tree :run-started task-tree)))
             (multiple-value-prog1
                 (let ((*task-tree* task-tree)
                       (*current-frame* (node-frame task-tree task-tree)))
                   (handler-bind (((or error plan-failure)
                                    (lambda (condition)
                                      (when new-run
                                        (setf (task-tree-node-failure task-tree) condition)))))
                     (funcall function)))
               (setf finished t)))
        (setf (task-tree-running-thread task-tree) nil)
        (when new-run
          (setf (task-tree-node-%ended-time task-tree) (projection-time)
                (task-tree-node-%ended-wall-time task-tree) (wall-time)
                (task-tree-node-status task-tree) (cond (finished :succeeded)
                                                        ((task-tree-node-failure task-tree) :failed)
                                                        (t :evaporated)))
          (notify task-tree :run-finished task-tree))))))

(defun call-top-level (name function)
  "Call FUNCTION as a new run of the task tree of the top-level plan NAME, or
of a new anonymous tree when NAME is NIL."
  (call-with-task-tree-run (if name (get-top-level-task-tree name) (make-task-tree))
                           function))

(defmacro top-level (&body body)
  "Run BODY as an anonymous top-level plan: its tasks are recorded in a new
task tree of their own, which nothing keeps.  Returns BODY's values."
  `(call-top-level nil (lambda () ,@body)))

(defmacro def-top-level-cram-function (name lambda-list &body body)
  "Define the top-level plan NAME: a function of LAMBDA-LIST whose every call
is a run of its own task tree (see `get-top-level-task-tree'), with BODY as
the tree's node `(top-level NAME)'.  The tree is kept from run to run, with
its code replacements and structural edits, which the next run follows."
  (multiple-value-bind (forms declarations documentation)
      (alexandria:parse-body body :documentation t)
    (let ((arguments (gensym "ARGUMENTS")))
      `(progn
         (setf (get ',name 'plan-type) :top-level-plan)
         (defun ,name (&rest ,arguments)
           ,@(when documentation (list documentation))
           (call-top-level ',name
                           (lambda ()
                             (call-as-task '(top-level ,name)
                                           '(replaceable-function ,name ,lambda-list ,@forms)
                                           (lambda ,lambda-list
                                             ,@declarations
                                             (block ,name (with-tags ,@forms)))
                                           ,arguments))))))))
