;;;; Tests of the execution trace file: saving a task tree and loading an equal one back.

(in-package #:cram-xform.language.tests)

(in-suite language)

(defun save-and-load (tree directory &optional (name "tree.trace"))
  "TREE saved in DIRECTORY and loaded back."
  (cpl:load-task-tree (cpl:save-task-tree tree (merge-pathnames name directory))))

(defun transported-tree-with-everything ()
  "A task tree of transport-all with failures, replacements, motions, an
inserted node, a tombstone and a stale node."
  (let ((tree (fresh-tree 'transport-all)))
    (with-performing () (transport-all '(:cup :milk :spoon)))
    (cpl:replace-task-code '(deliver-elsewhere (at :table))
                           (lambda (action) (exe:perform (action :delivering (list action :table))))
                           (transport-step 0 1))
    (exe:insert-perform-node (action :fetching :tray) (transport-node 1) :position 0)
    (cpl:remove-task-node (transport-step 1 2))
    (let ((ticks 0d0))
      (let ((cpl:*projection-clock* (lambda () (incf ticks 0.5d0))))
        (with-performing (:failing (lambda (action)
                                     (cpl:attach-motion (list :motion (test-action-object action) 1.5d0))
                                     (and (eq (test-action-object action) :tray)
                                          (make-condition 'common-fail:object-not-found
                                                          :object action))))
          (handler-case (transport-all '(:cup :milk))
            (common-fail:object-not-found () nil)))))
    tree))

(test save-and-load-give-an-equal-tree
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((tree (transported-tree-with-everything))
           (loaded (save-and-load tree directory)))
      (is (cpl:task-trees-equal tree loaded))
      (let ((other (save-and-load tree directory "other.trace")))
        (setf (cpl:task-tree-node-motions (second (cpl:flatten-task-tree other))) '((:moved)))
        (is (not (cpl:task-trees-equal tree other))))
      (is (eq 'transport-all (cpl:task-tree-name loaded)))
      (is (= (cpl:task-tree-size tree) (cpl:task-tree-size loaded)))
      (is (equal (mapcar #'cpl:task-tree-node-path (cpl:flatten-task-tree tree))
                 (mapcar #'cpl:task-tree-node-path (cpl:flatten-task-tree loaded))))
      (is (equal (mapcar #'cpl:task-tree-node-status (cpl:flatten-task-tree tree))
                 (mapcar #'cpl:task-tree-node-status (cpl:flatten-task-tree loaded))))
      (is (equal (mapcar #'cpl:stale-task-tree-node-p (cpl:flatten-task-tree tree))
                 (mapcar #'cpl:stale-task-tree-node-p (cpl:flatten-task-tree loaded))))
      (is (equal (mapcar #'cpl:task-tree-node-ended-time (cpl:flatten-task-tree tree))
                 (mapcar #'cpl:task-tree-node-ended-time (cpl:flatten-task-tree loaded))))
      (is (equal (mapcar #'cpl:task-tree-node-created-wall-time (cpl:flatten-task-tree tree))
                 (mapcar #'cpl:task-tree-node-created-wall-time (cpl:flatten-task-tree loaded)))))))

(test a-loaded-trace-answers-the-same-queries
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((tree (transported-tree-with-everything))
           (loaded (save-and-load tree directory))
           (path (cpl:task-tree-node-path (transport-step 0 1)))
           (node (cpl:task-tree-node path loaded)))
      (is (equalp (tree-actions 'transport-all) (node-actions (perform-nodes loaded))))
      (is (equal '(deliver-elsewhere (at :table))
                 (cpl:code-sexp (first (cpl:task-tree-node-code-replacements node)))))
      (is (equal '(exe:perform exe::?designator) (cpl:code-sexp (cpl:task-tree-node-code node))))
      (is (equalp (exe:perform-node-designator (transport-step 0 1)) (exe:perform-node-designator node)))
      (is (equal '((:motion :cup 1.5d0))
                 (cpl:task-tree-node-motions
                  (cpl:task-tree-node (cpl:task-tree-node-path (transport-step 0 0)) loaded))))
      (let ((tray (cpl:task-tree-node (cpl:task-tree-node-path (transport-step 1 0)) loaded)))
        (is (cpl:task-tree-node-inserted-p tray))
        (is (eq :failed (cpl:task-tree-node-status tray)))
        (is (typep (cpl:task-tree-node-failure tray) 'common-fail:object-not-found))
        (is (eq (exe:perform-node-designator tray)
                (common-fail:object-not-found-object (cpl:task-tree-node-failure tray)))))
      (is (null (cpl:code-function (cpl:task-tree-node-code node))))
      (signals cpl:task-not-executable (cpl:execute-task-tree-node node)))))

(test a-loaded-trace-follows-its-edits-like-the-live-one
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((tree (fresh-tree 'transport-all)))
      (with-performing () (transport-all '(:cup :milk)))
      (cpl:remove-task-node (transport-step 0 1))
      (let ((loaded (save-and-load tree directory)))
        (cpl:register-top-level-task-tree 'transport-all loaded)
        (is (eq loaded (cpl:get-top-level-task-tree 'transport-all)))
        (with-performing ()
          (transport-all '(:cup :milk))
          (is (equal '((:fetching :cup) (:fetching :milk) (:delivering :milk)) (performed))))
        (is (= 2 (cpl:task-tree-run-count loaded)))))))

(defstruct opaque-thing
  "A structure nobody taught the trace file."
  (weight 3))

(test objects-without-an-encoding-load-as-unknown-objects
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((tree nil))
      (cpl:top-level
        (setf tree cpl:*task-tree*)
        (cpl:call-as-task '(weighing) '(weigh thing) #'identity (list (make-opaque-thing))))
      (let* ((loaded (save-and-load tree directory))
             (parameter (first (cpl:task-tree-node-parameters
                                (first (cpl:task-tree-node-children loaded))))))
        (is (cpl:unknown-trace-object-p parameter))
        (is (eq :unknown (cpl:unknown-trace-object-type parameter)))
        (is (search "OPAQUE-THING" (second (cpl:unknown-trace-object-data parameter))))))))

(test shared-objects-stay-shared-and-awkward-lists-survive
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((shared (action :fetching :cup))
           (awkward (list '(:%ref 1) '(a . b) (list 1 shared) "text" #\c 2/3 -1.5d0
                          (make-array 3 :element-type 'double-float :initial-contents '(1d0 2d0 3d0))
                          (cons 1 shared)))
           (tree nil))
      (cpl:top-level
        (setf tree cpl:*task-tree*)
        (cpl:call-as-task '(holding) '(hold) (lambda (&rest arguments) arguments)
                          (list shared awkward)))
      (let* ((loaded (save-and-load tree directory))
             (node (first (cpl:task-tree-node-children loaded)))
             (parameters (cpl:task-tree-node-parameters node)))
        (destructuring-bind (loaded-shared loaded-awkward) parameters
          (is (equalp shared loaded-shared))
          (is (eq loaded-shared (second (third loaded-awkward))))
          (is (eq loaded-shared (cdr (ninth loaded-awkward))))
          (is (equalp awkward loaded-awkward))
          (is (equal '(:%ref 1) (first loaded-awkward))))
        (is (equalp (cpl:task-tree-node-result (first (cpl:task-tree-node-children tree)))
                    (cpl:task-tree-node-result node)))))))

(test bad-trace-files-say-what-is-wrong
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((not-a-trace (merge-pathnames "not-a-trace.trace" directory))
          (future (merge-pathnames "future.trace" directory))
          (broken (merge-pathnames "broken.trace" directory)))
      (with-open-file (out not-a-trace :direction :output) (print '(hello world) out))
      (with-open-file (out future :direction :output)
        (print '(:cram-xform-trace :version 99 :name nil :run 0) out))
      (with-open-file (out broken :direction :output)
        (print '(:cram-xform-trace :version 1 :name nil :run 1) out)
        (print '(:node 1 nil :form nil :call 1 :ordinal 0 :status :created :run 1
                 :times (0d0 0d0 0d0) :wall-times (0d0 0d0 0d0)) out)
        (print '(:node 2 7 :form (x) :call 1 :ordinal 1 :status :created :run 1
                 :times (0d0 0d0 0d0) :wall-times (0d0 0d0 0d0)) out))
      (dolist (file (list not-a-trace future broken))
        (let ((failure (handler-case (progn (cpl:load-task-tree file) nil)
                         (cpl:trace-file-error (failure) failure))))
          (is (typep failure 'cpl:trace-file-error))
          (is (search (file-namestring file) (princ-to-string failure))))))))
