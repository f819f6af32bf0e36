;;;; Benchmarks of the language layer: the cost of recording a task tree, per task and per node.

(defpackage #:cram-xform.language.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.language.bench)

(cpl:def-cram-function nested-task (width depth)
  (when (plusp depth)
    (dotimes (index width)
      (nested-task width (1- depth)))))

(cpl:def-top-level-cram-function nested-tasks (width depth)
  (dotimes (index width)
    (nested-task width (1- depth))))

(defparameter *width* 10
  "The children of each task of the benchmark plan.")

(defparameter *depth* 5
  "The levels of the benchmark plan: 10 + 100 + ... + 100,000 tasks.")

(defun run-nested-tasks ()
  "Run the benchmark plan once; its number of tasks."
  (nested-tasks *width* *depth*)
  (1- (cpl:task-tree-size (first (cpl:task-tree-node-children
                                  (cpl:get-top-level-task-tree 'nested-tasks))))))

(defun bytes-consed-by (thunk)
  "The bytes THUNK allocates."
  (let ((before (sb-ext:get-bytes-consed)))
    (funcall thunk)
    (- (sb-ext:get-bytes-consed) before)))

(defun list-bytes (list)
  "The bytes of the conses of LIST."
  (* (length list) (sb-ext:primitive-object-size (list nil))))

(defun code-bytes (code)
  "The bytes CODE owns: the struct and its parameter list (its sexp and
function are shared by every call of the same plan)."
  (if code
      (+ (sb-ext:primitive-object-size code) (list-bytes (cpl:code-parameters code)))
      0))

(defun tree-bytes (tree)
  "The bytes of the objects TREE owns: its node structs, their code structs
and parameter lists, and the conses of the children and replacement lists."
  (let ((bytes 0))
    (cpl:map-task-tree (lambda (node)
                         (incf bytes (+ (sb-ext:primitive-object-size node)
                                        (code-bytes (cpl:task-tree-node-code node))
                                        (list-bytes (cpl:task-tree-node-children node))
                                        (list-bytes (cpl:task-tree-node-code-replacements node))
                                        (reduce #'+ (mapcar #'code-bytes
                                                            (cpl:task-tree-node-code-replacements node))))))
                       tree)
    bytes))

(define-benchmark recording-nested-tasks (:layer :language)
  (cpl:remove-top-level-task-tree 'nested-tasks)
  (let ((tasks (run-nested-tasks)))
    (figure "tasks in the plan (10 wide, 5 deep)" tasks "tasks")
    (figure "first run, growing the tree"
            (operations-per-second (lambda ()
                                     (cpl:remove-top-level-task-tree 'nested-tasks)
                                     (run-nested-tasks))
                                   :operations-per-call tasks)
            "tasks/s" ">= 200,000")
    (figure "later run, matching the calls to the tree"
            (operations-per-second #'run-nested-tasks :operations-per-call tasks)
            "tasks/s" ">= 200,000")
    (let ((count 0))
      (cpl:with-task-tree-observer ((lambda (event node)
                                      (declare (ignore event node))
                                      (incf count)))
        (figure "later run, with an observer"
                (operations-per-second #'run-nested-tasks :operations-per-call tasks)
                "tasks/s")))
    (figure "allocated per task in a first run"
            (progn (cpl:remove-top-level-task-tree 'nested-tasks)
                   (/ (bytes-consed-by #'run-nested-tasks) tasks 1d0))
            "bytes")
    (let ((tree (cpl:get-top-level-task-tree 'nested-tasks)))
      (figure "memory per node (objects the tree owns)"
              (/ (tree-bytes tree) (cpl:task-tree-size tree) 1d0)
              "bytes" "< 1,024"))
    (let ((file (merge-pathnames "build/language-bench.trace" cl-user::*cram-xform-root*)))
      (ensure-directories-exist file)
      (figure "saving the trace"
              (/ tasks (seconds-of (lambda ()
                                     (cpl:save-task-tree (cpl:get-top-level-task-tree 'nested-tasks)
                                                         file))))
              "nodes/s")
      (figure "trace file size per node"
              (/ (with-open-file (in file) (file-length in)) (+ tasks 2) 1d0)
              "bytes")
      (figure "loading the trace"
              (/ tasks (seconds-of (lambda () (cpl:load-task-tree file))))
              "nodes/s")
      (delete-file file))
    (cpl:remove-top-level-task-tree 'nested-tasks)))
