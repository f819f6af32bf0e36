;;;; The execution trace file: saving a whole task tree as versioned s-expressions and loading it back.

(in-package #:cram-xform.language)

;;; Format, version 1.  A text file of s-expressions, read with the standard
;;; syntax (symbols with their package prefixes, double floats with d0):
;;;
;;;   (:cram-xform-trace :version 1 :name <top-level name> :run <run count>
;;;    :node-count <n> :saved-at <wall-clock seconds>)
;;;   then, in an order where everything is defined before it is used:
;;;   (:object <id> <type> . <data>)   an object the language does not know
;;;                                    (designator, pose, condition, ...)
;;;   (:sexp <id> <value>)             a code sexp, shared by the nodes it describes
;;;   (:node <id> <parent id or NIL> . <plist>), parents before children,
;;;                                    children in order, the root first
;;;
;;; A node's plist: :form, :call (its :call n), :ordinal (which call of its
;;; form in its parent it matches), :inserted (placed by a structural edit),
;;; :status, :run, :times and :wall-times (created, started, ended), :code and
;;; :replacements ((<sexp id> <parameters>), the function is not saved),
;;; :result, :failure, :motions and :tombstones ((form . ordinal) of the
;;; calls removed or moved away).
;;;
;;; Values are written as themselves when they are numbers, characters,
;;; strings, symbols or lists of values; any other object as (:%ref <id>),
;;; defined once by an :object form whose type and data come from
;;; `encode-trace-object', so an object shared by several nodes is one object
;;; again after loading.  A list whose first element is :%ref, :%quote or
;;; :%dotted is written as (:%quote . elements); a list ending in an object
;;; instead of NIL as (:%dotted (elements) tail).

(defconstant +trace-format-version+ 1
  "The version of the execution trace format `save-task-tree' writes.")

(defgeneric encode-trace-object (object)
  (:documentation "A list (TYPE . DATA) that describes OBJECT in a trace
file: TYPE a keyword naming its kind, DATA a list of values, which may hold
further objects.  The upper layers specialise it for designators and poses,
together with `decode-trace-object'.  Objects nobody specialises it for are
saved as their printed representation and load as `unknown-trace-object's."))

(defgeneric decode-trace-object (type data)
  (:documentation "The object of kind TYPE (a keyword) described by DATA (a
list of loaded values), as `encode-trace-object' wrote it.  Specialise it with
an EQL specialiser on TYPE."))

(defstruct (unknown-trace-object (:constructor make-unknown-trace-object (type data)))
  "An object a trace file holds but this image cannot rebuild: TYPE names its
kind, DATA is what was saved of it."
  (type nil)
  (data nil))

(setf (documentation 'unknown-trace-object-p 'function)
      "True when OBJECT stands for an object a trace held but this image could not rebuild."
      (documentation 'unknown-trace-object-type 'function)
      "The kind of object the unknown trace object OBJECT stands for."
      (documentation 'unknown-trace-object-data 'function)
      "What the trace file saved of the object the unknown trace object OBJECT stands for.")

(define-condition trace-file-error (error)
  ((pathname :initarg :pathname :reader trace-file-error-pathname)
   (message :initarg :message :reader trace-file-error-message))
  (:documentation "A trace file cannot be written or read; the message says
what was wrong and where.")
  (:report (lambda (condition stream)
             (format stream "Execution trace ~a: ~a"
                     (trace-file-error-pathname condition)
                     (trace-file-error-message condition)))))

;;; Objects the language knows how to save.

(defmethod encode-trace-object (object)
  (list :unknown (type-of object) (let ((*print-readably* nil)) (prin1-to-string object))))

(defmethod encode-trace-object ((condition condition))
  (let ((class (class-of condition)))
    (list :condition (class-name class)
          (loop for slot in (sb-mop:class-slots class)
                for initarg = (first (sb-mop:slot-definition-initargs slot))
                for name = (sb-mop:slot-definition-name slot)
                when (and initarg (slot-boundp condition name))
                  append (list initarg (slot-value condition name)))
          (let ((*print-readably* nil))
            (handler-case (princ-to-string condition)
              (error () (format nil "~s" (type-of condition))))))))

(defmethod encode-trace-object ((array array))
  (list :array (array-element-type array) (array-dimensions array)
        (loop for index below (array-total-size array)
              collect (row-major-aref array index))))

(defmethod encode-trace-object ((table hash-table))
  (list :hash-table (hash-table-test table)
        (loop for key being the hash-keys of table using (hash-value value)
              collect (list key value))))

(defmethod encode-trace-object ((pathname pathname))
  (list :pathname (namestring pathname)))

(defmethod decode-trace-object (type data)
  (make-unknown-trace-object type data))

(defmethod decode-trace-object ((type (eql :condition)) data)
  (destructuring-bind (class-name initargs report) data
    (or (and (symbolp class-name)
             (find-class class-name nil)
             (ignore-errors (apply #'make-condition class-name initargs)))
        (make-unknown-trace-object :condition (list class-name report)))))

(defmethod decode-trace-object ((type (eql :array)) data)
  (destructuring-bind (element-type dimensions contents) data
    (let ((array (make-array dimensions :element-type element-type)))
      (loop for value in contents
            for index from 0
            do (setf (row-major-aref array index) value))
      array)))

(defmethod decode-trace-object ((type (eql :hash-table)) data)
  (destructuring-bind (test entries) data
    (let ((table (make-hash-table :test test)))
      (loop for (key value) in entries
            do (setf (gethash key table) value))
      table)))

(defmethod decode-trace-object ((type (eql :pathname)) data)
  (pathname (first data)))

;;; Encoding.

(defvar *value-markers* '(:%ref :%quote :%dotted)
  "The keywords that start the lists standing for objects and escaped lists.")

(defstruct (trace-encoder (:constructor make-trace-encoder (emit)))
  "The state of writing one trace: EMIT is called on each definition form."
  (emit nil)
  (objects (make-hash-table :test 'eq))
  (sexps (make-hash-table :test 'eq))
  (next-id 0))

(defun primitive-value-p (value)
  "True when VALUE is written as itself."
  (typep value '(or number character string symbol)))

(defun encode-value (encoder value)
  "VALUE as it is written, emitting the definitions of the objects it holds."
  (cond ((primitive-value-p value) value)
        ((consp value) (encode-list encoder value))
        (t (list :%ref (object-id encoder value)))))

(defun encode-list (encoder list)
  "LIST as it is written."
  (let* ((items '())
         (tail (loop for rest = list then (cdr rest)
                     while (consp rest)
                     do (push (encode-value encoder (car rest)) items)
                     finally (return rest)))
         (items (nreverse items)))
    (cond ((not (primitive-value-p tail))
           (list :%dotted items (encode-value encoder tail)))
          ((member (car list) *value-markers*)
           (list* :%quote (if tail (append items tail) items)))
          (tail (append items tail))
          (t items))))

(defun object-id (encoder object)
  "The id of OBJECT in the trace, emitting its definition the first time."
  (let* ((objects (trace-encoder-objects encoder))
         (id (gethash object objects)))
    (cond ((eq id :in-progress)
           (error "The object ~s contains itself; a trace cannot hold cyclic objects." object))
          (id id)
          (t
           (setf (gethash object objects) :in-progress)
           (let ((description (encode-trace-object object)))
             (unless (and (consp description) (symbolp (first description))
                          (alexandria:proper-list-p description))
               (error "encode-trace-object returned ~s for ~s, not a list (type . data)."
                      description object))
             (let ((data (encode-value encoder (rest description)))
                   (new-id (incf (trace-encoder-next-id encoder))))
               (funcall (trace-encoder-emit encoder)
                        (list* :object new-id (first description) data))
               (setf (gethash object objects) new-id)))))))

(defun sexp-id (encoder sexp)
  "The id of the code sexp SEXP in the trace, emitting it the first time."
  (let ((sexps (trace-encoder-sexps encoder)))
    (or (gethash sexp sexps)
        (let ((value (encode-value encoder sexp))
              (id (incf (trace-encoder-next-id encoder))))
          (funcall (trace-encoder-emit encoder) (list :sexp id value))
          (setf (gethash sexp sexps) id)))))

(defun encode-code (encoder code)
  "CODE as a node's plist holds it."
  (and code
       (list (sexp-id encoder (code-sexp code))
             (encode-value encoder (code-parameters code)))))

(defun node-plist (encoder node)
  "The plist that describes NODE in a trace."
  (list :form (encode-value encoder (task-tree-node-form node))
        :call (task-tree-node-call-number node)
        :ordinal (task-tree-node-ordinal node)
        :inserted (task-tree-node-inserted-p node)
        :status (task-tree-node-status node)
        :run (task-tree-node-run node)
        :times (list (task-tree-node-%created-time node)
                     (task-tree-node-%started-time node)
                     (task-tree-node-%ended-time node))
        :wall-times (list (task-tree-node-%created-wall-time node)
                          (task-tree-node-%started-wall-time node)
                          (task-tree-node-%ended-wall-time node))
        :code (encode-code encoder (task-tree-node-code node))
        :replacements (mapcar (lambda (code) (encode-code encoder code))
                              (task-tree-node-code-replacements node))
        :result (encode-value encoder (task-tree-node-result node))
        :failure (encode-value encoder (task-tree-node-failure node))
        :motions (encode-value encoder (task-tree-node-motions node))
        :tombstones (encode-value encoder (task-tree-node-tombstones node))))

(defun task-tree-trace-forms (task-tree)
  "The forms a trace of TASK-TREE holds after its header, in order."
  (check-type task-tree task-tree)
  (let* ((forms '())
         (encoder (make-trace-encoder (lambda (form) (push form forms))))
         (node-ids (make-hash-table :test 'eq))
         (next-node-id 0))
    (map-task-tree (lambda (node)
                     (let ((id (setf (gethash node node-ids) (incf next-node-id)))
                           (plist (node-plist encoder node)))
                       (push (list* :node id (gethash (task-tree-node-parent node) node-ids) plist)
                             forms)))
                   task-tree)
    (nreverse forms)))

(defun task-trees-equal (task-tree other-task-tree)
  "True when TASK-TREE and OTHER-TASK-TREE record the same thing: the same
nodes in the same places, with equal codes, parameters, statuses, times,
results, failures and motions (objects compared by what their trace holds)."
  (and (eq (task-tree-name task-tree) (task-tree-name other-task-tree))
       (= (task-tree-run-count task-tree) (task-tree-run-count other-task-tree))
       (equal (task-tree-trace-forms task-tree) (task-tree-trace-forms other-task-tree))))

(defun save-task-tree (task-tree pathname)
  "Write TASK-TREE as an execution trace file (format `+trace-format-version+',
described in this file) to PATHNAME.  Returns PATHNAME."
  (check-type task-tree task-tree)
  (let ((forms (task-tree-trace-forms task-tree)))
    (with-open-file (stream pathname :direction :output :if-exists :supersede
                                     :if-does-not-exist :create)
      (with-standard-io-syntax
        (let ((*package* (find-package :keyword))
              (*print-readably* t)
              (*print-circle* nil)
              (*print-pretty* nil))
          (format stream ";;;; cram-xform execution trace, format version ~d: one task tree, ~
                          read with the standard syntax; see cpl:save-task-tree.~%"
                  +trace-format-version+)
          (prin1 (list :cram-xform-trace :version +trace-format-version+
                       :name (task-tree-name task-tree)
                       :run (task-tree-run-count task-tree)
                       :node-count (count :node forms :key #'first)
                       :saved-at (wall-time))
                 stream)
          (terpri stream)
          (dolist (form forms)
            (handler-case (prin1 form stream)
              (print-not-readable (condition)
                (error 'trace-file-error
                       :pathname pathname
                       :message (format nil "cannot write ~s readably in ~s"
                                        (print-not-readable-object condition) form))))
            (terpri stream)))))
    pathname))

;;; Decoding.

(defstruct (trace-decoder (:constructor make-trace-decoder (pathname)))
  "The state of reading one trace."
  (pathname nil)
  (objects (make-hash-table))
  (sexps (make-hash-table))
  (nodes (make-hash-table)))

(defun decoding-error (decoder format-control &rest arguments)
  "Signal a `trace-file-error' for DECODER's file."
  (error 'trace-file-error :pathname (trace-decoder-pathname decoder)
                           :message (apply #'format nil format-control arguments)))

(defun decode-value (decoder value)
  "The value VALUE, as written, stands for."
  (if (atom value)
      value
      (case (first value)
        (:%ref (multiple-value-bind (object found)
                   (gethash (second value) (trace-decoder-objects decoder))
                 (unless found
                   (decoding-error decoder "the object ~s is used before it is defined" (second value)))
                 object))
        (:%quote (decode-list decoder (rest value)))
        (:%dotted (let ((items (mapcar (lambda (item) (decode-value decoder item)) (second value))))
                    (setf (cdr (last items)) (decode-value decoder (third value)))
                    items))
        (t (decode-list decoder value)))))

(defun decode-list (decoder list)
  "The list LIST, as written, stands for."
  (let* ((items '())
         (tail (loop for rest = list then (cdr rest)
                     while (consp rest)
                     do (push (decode-value decoder (car rest)) items)
                     finally (return rest)))
         (items (nreverse items)))
    (if tail
        (progn (setf (cdr (last items)) tail) items)
        items)))

(defun decode-code (decoder description)
  "The code DESCRIPTION, as a node's plist holds it, stands for."
  (and description
       (destructuring-bind (sexp-id parameters) description
         (make-code :sexp (multiple-value-bind (sexp found)
                              (gethash sexp-id (trace-decoder-sexps decoder))
                            (unless found
                              (decoding-error decoder "the sexp ~s is used before it is defined" sexp-id))
                            sexp)
                    :parameters (decode-value decoder parameters)))))

(defun decode-node (decoder root id parent-id plist)
  "Make the node ID of the trace, a child of PARENT-ID (ROOT when the node is
the root)."
  (flet ((field (key) (decode-value decoder (getf plist key))))
    (let* ((parent (and parent-id
                        (or (gethash parent-id (trace-decoder-nodes decoder))
                            (decoding-error decoder "the node ~s comes before its parent ~s"
                                            id parent-id))))
           (node (if parent
                     (%make-task-tree-node :parent parent)
                     root)))
      (destructuring-bind (created started ended) (getf plist :times)
        (destructuring-bind (created-wall started-wall ended-wall) (getf plist :wall-times)
          (setf (task-tree-node-form node) (field :form)
                (task-tree-node-call-number node) (getf plist :call)
                (task-tree-node-ordinal node) (getf plist :ordinal)
                (task-tree-node-flags node) (if (getf plist :inserted) +inserted-flag+ 0)
                (task-tree-node-status node) (getf plist :status)
                (task-tree-node-run node) (getf plist :run)
                (task-tree-node-%created-time node) created
                (task-tree-node-%started-time node) started
                (task-tree-node-%ended-time node) ended
                (task-tree-node-%created-wall-time node) created-wall
                (task-tree-node-%started-wall-time node) started-wall
                (task-tree-node-%ended-wall-time node) ended-wall
                (task-tree-node-code node) (decode-code decoder (getf plist :code))
                (task-tree-node-code-replacements node)
                (mapcar (lambda (code) (decode-code decoder code)) (getf plist :replacements))
                (task-tree-node-result node) (field :result)
                (task-tree-node-failure node) (field :failure)
                (task-tree-node-motions node) (field :motions)
                (task-tree-node-tombstones node) (field :tombstones))))
      (when parent
        (push node (task-tree-node-children parent)))
      (setf (gethash id (trace-decoder-nodes decoder)) node))))

(defun read-trace-form (decoder stream)
  "The next form of the trace STREAM, or NIL at its end."
  (handler-case (read stream nil nil)
    (reader-error (condition)
      (decoding-error decoder "unreadable at position ~d: ~a" (file-position stream) condition))
    (end-of-file ()
      (decoding-error decoder "ends inside a form"))))

(defun load-task-tree (pathname &key register)
  "Read the execution trace file PATHNAME back into a task tree, which
answers the same queries as the tree that was saved (its code functions
excepted: they are not saved).  With REGISTER, make it the task tree of its
top-level plan (see `register-top-level-task-tree').  Returns the tree."
  (let ((decoder (make-trace-decoder pathname)))
    (with-open-file (stream pathname :direction :input)
      (with-standard-io-syntax
        (let ((*package* (find-package :keyword))
              (*read-eval* nil))
          (let ((header (read-trace-form decoder stream)))
            (unless (and (consp header) (eq (first header) :cram-xform-trace))
              (decoding-error decoder "is not an execution trace (it starts with ~s)" header))
            (let ((version (getf (rest header) :version)))
              (unless (eql version +trace-format-version+)
                (decoding-error decoder "has format version ~s; this image reads version ~d"
                                version +trace-format-version+)))
            (let ((root (make-task-tree :name (getf (rest header) :name))))
              (setf (task-tree-run-count root) (getf (rest header) :run))
              (loop for form = (read-trace-form decoder stream)
                    while form
                    do (handler-case (load-trace-form decoder root form)
                         (trace-file-error (condition) (error condition))
                         (error (condition)
                           (decoding-error decoder "cannot load the form ~s: ~a"
                                           form condition))))
              (map-task-tree (lambda (node)
                               (setf (task-tree-node-children node)
                                     (nreverse (task-tree-node-children node))))
                             root)
              (when register
                (register-top-level-task-tree (task-tree-name root) root))
              root)))))))

(defun load-trace-form (decoder root form)
  "Take FORM, one form after the header of a trace, into the tree ROOT."
  (case (first form)
    (:object (destructuring-bind (id type &rest data) (rest form)
               (setf (gethash id (trace-decoder-objects decoder))
                     (decode-trace-object type (decode-list decoder data)))))
    (:sexp (destructuring-bind (id value) (rest form)
             (setf (gethash id (trace-decoder-sexps decoder)) (decode-value decoder value))))
    (:node (destructuring-bind (id parent-id &rest plist) (rest form)
             (decode-node decoder root id parent-id plist)))
    (t (decoding-error decoder "has the unknown form ~s" form))))
