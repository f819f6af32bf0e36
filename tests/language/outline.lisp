;;;; Tests of the text outline of a task tree.

(in-package #:cram-xform.language.tests)

(in-suite language)

(defun outline-lines (node &rest arguments)
  "The lines of NODE's outline."
  (uiop:split-string (string-right-trim '(#\Newline) (apply #'cpl:task-tree-outline node arguments))
                     :separator '(#\Newline)))

(test the-outline-has-one-indented-line-per-node
  (let* ((tree (transported-tree-with-everything))
         (lines (outline-lines tree)))
    (is (= (cpl:task-tree-size tree) (length lines)))
    (is (equal "transport-all  failed" (first lines)))
    (is (equal "  top-level transport-all (:CUP :MILK)  failed" (second lines)))
    (is (equal "    transport :cup  succeeded" (third lines)))
    (is (equal "      perform #2 delivering cup  succeeded  [replaced by (deliver-elsewhere (at :table))]"
               (fifth lines)))
    (is (find "      perform #3 fetching tray  failed  [inserted]" lines :test #'equal))
    (is (find "    transport #3 :spoon  succeeded  [stale]" lines :test #'equal))))

(test the-outline-stops-at-the-depth-asked-for
  (let ((lines (outline-lines (transported-tree-with-everything) :max-depth 1)))
    (is (equal '("transport-all  failed" "  top-level transport-all (:CUP :MILK)  failed" "    ... 10 nodes below")
               lines))))
