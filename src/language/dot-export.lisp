;;;; Pictures of a task tree: node labels, Graphviz DOT and SVG through dot.

(in-package #:cram-xform.language)

(defgeneric parameter-label (parameter)
  (:documentation "A short text for PARAMETER (a node's argument) in task tree
pictures and outlines.  The upper layers specialise it, so that an action
designator reads as its type and object (\"transporting cup\").")
  (:method (parameter)
    (let ((*print-length* 4) (*print-level* 2) (*print-readably* nil) (*print-pretty* nil))
      (shorten (if (symbolp parameter)
                   (string-downcase (prin1-to-string parameter))
                   (prin1-to-string parameter))
               40))))

(defun shorten (text length)
  "TEXT, cut to at most LENGTH characters."
  (if (<= (length text) length)
      text
      (concatenate 'string (subseq text 0 (max 0 (- length 3))) "...")))

(defun form-label (form)
  "A short text for the path form FORM."
  (let ((*print-readably* nil) (*print-pretty* nil))
    (cond ((and (eq (first form) 'goal) (consp (second form)))
           (format nil "~(~a~)" (first (second form))))
          ((and (member (first form) '(top-level tagged)) (rest form))
           (format nil "~(~a ~a~)" (first form) (second form)))
          ((and (eq (first form) 'branch) (rest form))
           (format nil "branch ~a" (second form)))
          (t (format nil "~(~a~)" (first form))))))

(defgeneric task-tree-node-label (node)
  (:documentation "The text for NODE in task tree pictures and outlines: its
form, call number and parameters (see `parameter-label').")
  (:method ((node task-tree-node))
    (if (task-tree-p node)
        (format nil "~(~a~)" (or (task-tree-name node) "task tree"))
        (format nil "~a~@[ #~d~]~{ ~a~}"
                (form-label (task-tree-node-form node))
                (let ((call-number (task-tree-node-call-number node)))
                  (and (> call-number 1) call-number))
                (mapcar #'parameter-label (task-tree-node-parameters node))))))

(defun status-colour (node)
  "The fill colour of NODE's status in pictures."
  (case (task-tree-node-status node)
    (:succeeded "palegreen")
    (:failed "salmon")
    (:running "gold")
    (:evaporated "khaki")
    (t "white")))

(defun dot-escape (text)
  "TEXT quoted for a DOT string."
  (with-output-to-string (out)
    (loop for character across text
          do (case character
               (#\" (write-string "\\\"" out))
               (#\\ (write-string "\\\\" out))
               (#\Newline (write-string "\\n" out))
               (t (write-char character out))))))

(defun replacement-label (node)
  "A short text for NODE's newest code replacement, or NIL."
  (let ((replacement (first (task-tree-node-code-replacements node))))
    (and replacement
         (let ((*print-length* 3) (*print-level* 2) (*print-readably* nil) (*print-pretty* nil))
           (shorten (format nil "~(~s~)" (code-sexp replacement)) 40)))))

(defun write-dot-node (node id cut-size stream)
  "Write NODE as the DOT node nID to STREAM; CUT-SIZE, when given, is the
number of nodes below NODE that the picture leaves out."
  (let ((replacement (replacement-label node)))
    (format stream "  n~d [label=\"~a\", fillcolor=\"~a\"~:[~;, peripheries=2~]~
                    ~:[~;, style=\"rounded,filled,dashed\"~]~:[~;, fontcolor=\"grey50\", color=\"grey50\"~]];~%"
            id
            (dot-escape (format nil "~a~%~(~a~)~@[~%replaced by ~a~]~:[~;~%(inserted)~]~@[~%~:d node~:p below~]"
                                (task-tree-node-label node)
                                (task-tree-node-status node)
                                replacement
                                (task-tree-node-inserted-p node)
                                cut-size))
            (status-colour node)
            replacement
            (task-tree-node-inserted-p node)
            (and (not (task-tree-p node)) (stale-task-tree-node-p node)))))

(defun write-task-tree-dot (task-tree &optional (stream *standard-output*) max-depth)
  "Write TASK-TREE (a task tree, or one of its nodes for its subtree) as a
Graphviz DOT digraph to STREAM: each node labelled with
`task-tree-node-label' and its status, filled with its status's colour
(green succeeded, red failed, yellow running, khaki evaporated, white
created), drawn with a double border and the replacement's sexp when it has a
code replacement, dashed when an edit placed it, grey when it is stale.
With MAX-DEPTH, only the nodes at most MAX-DEPTH levels below TASK-TREE are
drawn, and a node at that depth with children says how many nodes are below
it.  Returns TASK-TREE."
  (let ((next-id 0))
    (format stream "digraph task_tree {~%  node [shape=box, style=\"rounded,filled\", fontname=\"Helvetica\"];~%")
    (labels ((draw (node depth parent-id)
               (let* ((id (incf next-id))
                      (children (task-tree-node-children node))
                      (cut (and max-depth children (>= depth max-depth))))
                 (write-dot-node node id (and cut (1- (task-tree-size node))) stream)
                 (when parent-id
                   (format stream "  n~d -> n~d;~%" parent-id id))
                 (unless cut
                   (dolist (child children)
                     (draw child (1+ depth) id))))))
      (draw task-tree 0 nil))
    (format stream "}~%")
    task-tree))

(defun task-tree-dot-string (task-tree &key max-depth)
  "TASK-TREE as a Graphviz DOT digraph, down to MAX-DEPTH levels below it
(see `write-task-tree-dot')."
  (with-output-to-string (stream)
    (write-task-tree-dot task-tree stream max-depth)))

(defun save-task-tree-dot (task-tree pathname &key max-depth)
  "Write TASK-TREE as a Graphviz DOT file to PATHNAME, down to MAX-DEPTH
levels below it (see `write-task-tree-dot').  Returns PATHNAME."
  (with-open-file (stream pathname :direction :output :if-exists :supersede
                                   :if-does-not-exist :create)
    (write-task-tree-dot task-tree stream max-depth))
  pathname)

(defun save-task-tree-svg (task-tree pathname &key max-depth)
  "Draw TASK-TREE as an SVG picture in PATHNAME, through Graphviz's dot, down
to MAX-DEPTH levels below it (see `write-task-tree-dot').  Returns PATHNAME;
signals an error with dot's message when dot fails."
  (multiple-value-bind (output error-output status)
      (with-input-from-string (input (task-tree-dot-string task-tree :max-depth max-depth))
        (uiop:run-program (list "dot" "-Tsvg" "-o" (uiop:native-namestring pathname))
                          :input input :output :string :error-output :string
                          :ignore-error-status t))
    (declare (ignore output))
    (unless (zerop status)
      (error "dot could not draw the task tree ~s into ~a (exit status ~d): ~a"
             (if (task-tree-p task-tree) (task-tree-name task-tree) task-tree) pathname status error-output))
    pathname))
