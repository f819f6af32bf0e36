;;;; Tests of task tree pictures: labels, DOT that dot accepts, SVG.

(in-package #:cram-xform.language.tests)

(in-suite language)

(defun dot-accepts-p (dot-text)
  "True when Graphviz's dot lays out DOT-TEXT without complaint."
  (multiple-value-bind (output error-output status)
      (with-input-from-string (input dot-text)
        (uiop:run-program '("dot" "-Tsvg") :input input :output :string :error-output :string
                                            :ignore-error-status t))
    (and (zerop status) (zerop (length error-output)) (search "<svg" output) t)))

(test the-dot-output-parses-with-dot
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((tree (transported-tree-with-everything))
           (dot (cpl:task-tree-dot-string tree)))
      (is (dot-accepts-p dot))
      (is (= (cpl:task-tree-size tree) (count-matches "[label=" dot)))
      (is (= (1- (cpl:task-tree-size tree)) (count-matches " -> " dot)))
      (is (dot-accepts-p (with-open-file (in (cpl:save-task-tree-dot tree (merge-pathnames "tree.dot" directory)))
                           (let ((text (make-string (file-length in))))
                             (subseq text 0 (read-sequence text in)))))))))

(defun count-matches (needle haystack)
  "How often NEEDLE occurs in HAYSTACK."
  (loop for start = 0 then (+ found (length needle))
        for found = (search needle haystack :start2 start)
        while found
        count t))

(test nodes-show-their-action-status-and-replacements
  (let* ((tree (transported-tree-with-everything))
         (dot (cpl:task-tree-dot-string tree)))
    (is (search "perform #2 delivering cup\\nsucceeded\\nreplaced by (deliver-elsewhere (at :table))" dot))
    (is (search "fillcolor=\"palegreen\", peripheries=2" dot))
    (is (search "perform #3 fetching tray\\nfailed\\n(inserted)\", fillcolor=\"salmon\"" dot))
    (is (search "style=\"rounded,filled,dashed\"" dot))
    (is (search "transport #3 :spoon" dot))
    (is (search "fontcolor=\"grey50\"" dot))))

(test a-goal-node-is-labelled-with-its-call-number-and-designator
  (let ((tree (fresh-tree 'three-transports)))
    (with-performing () (three-transports))
    (is (equal "perform #2 transporting milk"
               (cpl:task-tree-node-label (cpl:task-tree-node (goal-path 2) tree))))
    (is (equal "perform transporting breakfast-cereal"
               (cpl:task-tree-node-label (cpl:task-tree-node (goal-path 1) tree))))
    (is (equal "top-level three-transports" (cpl:task-tree-node-label (top-level-node 'three-transports))))))

(test labels-with-quotes-stay-valid-dot
  (let ((tree nil))
    (cpl:top-level
      (setf tree cpl:*task-tree*)
      (cpl:call-as-task '(say) '(say text) #'identity (list "a \"quoted\" \\ word")))
    (is (dot-accepts-p (cpl:task-tree-dot-string tree)))))

(test pictures-stop-at-the-depth-asked-for-saying-how-much-they-leave-out
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((tree (fresh-tree 'three-transports)))
      (with-performing () (three-transports))
      (let ((dot (cpl:task-tree-dot-string tree :max-depth 1)))
        (is (dot-accepts-p dot))
        (is (= 2 (count-matches "[label=" dot)) "the root and the plan")
        (is (= 1 (count-matches " -> " dot)))
        (is (search "top-level three-transports\\nsucceeded\\n3 nodes below\"" dot)))
      (is (= 5 (count-matches "[label=" (cpl:task-tree-dot-string tree :max-depth 2))))
      (is (null (search "nodes below" (cpl:task-tree-dot-string tree :max-depth 2))) "leaves hide nothing")
      (let ((subtree (cpl:task-tree-dot-string (top-level-node 'three-transports))))
        (is (= 4 (count-matches "[label=" subtree)) "a node's subtree")
        (is (= 3 (count-matches " -> " subtree)))
        (is (dot-accepts-p subtree)))
      (is (search "3 nodes below" (uiop:read-file-string
                                   (cpl:save-task-tree-svg tree (merge-pathnames "cut.svg" directory) :max-depth 1))))
      (is (= 2 (count-matches "[label=" (uiop:read-file-string
                                         (cpl:save-task-tree-dot tree (merge-pathnames "cut.dot" directory)
                                                                 :max-depth 1))))))))

(test svg-is-drawn-through-dot
  (cram-xform.tests:with-temporary-directory (directory)
    (fresh-tree 'three-transports)
    (with-performing () (three-transports))
    (let ((svg (cpl:save-task-tree-svg (cpl:get-top-level-task-tree 'three-transports)
                                       (merge-pathnames "tree.svg" directory))))
      (is (probe-file svg))
      (with-open-file (in svg)
        (is (search "<svg" (let ((text (make-string (min 2000 (file-length in)))))
                             (subseq text 0 (read-sequence text in)))))))))
