;;;; The designator protocol: properties, designator classes, equating, successor chains and references.

(in-package #:cram-xform.designators)

;;; A designator describes an entity (an object, a location, an action, a
;;; motion) by its properties, a list of (key value...) lists with keyword
;;; keys.  When the robot decides that two designators describe the same
;;; entity it equates them: they form a chain, from the first designator
;;; (first-desig) to the youngest (current-desig), each designator's
;;; successor the one equated to it next.  Each resolution step that finds
;;; something new (a perceived object, the next location sample) adds a
;;; designator to the chain, so the chain is the entity's history.

(defclass designator ()
  ((description :initarg :description :initform '() :reader description
                :documentation "The properties: a list of (key value...) lists.")
   (quantifier :initarg :quantifier :initform :a :reader quantifier
               :documentation "How the designator was written: :a, :an or :all.")
   (timestamp :initarg :timestamp :initform nil :reader timestamp
              :documentation "The projection time (seconds) at which the
designator got its reference, NIL while it has none.")
   (parent :initform nil :reader parent
           :documentation "The designator this one was equated to, or NIL.")
   (successor :initform nil :reader successor
              :documentation "The designator equated to this one next, or NIL.")
   (effective :initform nil :reader effective
              :documentation "True once the designator references something.")
   (data :initarg :data :initform nil :reader designator-data
         :documentation "What the designator references, once it does.")
   (lock :initform (sb-thread:make-mutex :name "designator") :reader designator-lock
         :documentation "Held while the designator is being referenced."))
  (:documentation "A symbolic description of an entity, as CRAM's designators."))

(defgeneric reference (designator)
  (:documentation "What DESIGNATOR designates, computed the first time and the
same after: a pose for a location designator, the object's data for an object
designator, the grounding (plan-function . arguments) for an action
designator.  A `designator-error' when there is none."))

(defgeneric next-solution (designator)
  (:documentation "A designator equated to DESIGNATOR that designates the next
solution of the same description (DESIGNATOR's successor when it has one
already), or NIL when there is no other solution."))

(defgeneric designator-type (designator)
  (:documentation "The keyword naming the kind of DESIGNATOR: :object,
:location, :action or :motion."))

(defgeneric properties (designator)
  (:documentation "The properties of DESIGNATOR, a list of (key value...)
lists, as its description."))

(defmethod properties ((designator designator))
  (description designator))

(defmethod reference :around ((designator designator))
  (sb-thread:with-recursive-lock ((designator-lock designator))
    (call-next-method)))

(defun designator-p (object)
  "True when OBJECT is a designator."
  (typep object 'designator))

;;; Designator classes by type

(defvar *designator-classes* '()
  "The designator classes by type, as (type-keyword . class-name).")

(defun register-designator-class (type class-name)
  "Make CLASS-NAME (a subclass of `designator') the class of designators of
TYPE, a keyword such as :location, for `make-designator' and the `a' macro."
  (check-type type keyword)
  (setf *designator-classes*
        (acons type class-name (remove type *designator-classes* :key #'car)))
  type)

(defun designator-class-name (type)
  "The name of the designator class registered for TYPE (a keyword, also
accepted in the plural: :objects); a `designator-error' when there is none."
  (let* ((name (string type))
         (singular (and (> (length name) 1) (char-equal #\S (char name (1- (length name))))
                        (subseq name 0 (1- (length name))))))
    (or (cdr (assoc name *designator-classes* :key #'symbol-name :test #'string=))
        (and singular
             (cdr (assoc singular *designator-classes* :key #'symbol-name :test #'string=)))
        (error 'designator-error
               :description (format nil "There is no designator type ~s (known: ~{~(~a~)~^, ~})"
                                    type (mapcar #'car *designator-classes*))))))

(defmethod designator-type ((designator designator))
  (or (car (rassoc (class-name (class-of designator)) *designator-classes*))
      :designator))

;;; Properties

(defun check-description (description)
  "Signal a `designator-error' unless DESCRIPTION is a list of properties,
each a proper list (key value...) with a symbol key."
  (unless (alexandria:proper-list-p description)
    (error 'designator-error
           :description (format nil "A designator's description must be a list of properties, not ~s"
                                description)))
  (dolist (property description)
    (unless (and (consp property) (alexandria:proper-list-p property)
                 (symbolp (first property)) (first property))
      (error 'designator-error
             :description (format nil "The designator property ~s is not a list (key value...) with a symbol key"
                                  property))))
  description)

(defun property-key-p (key name)
  "True when the property key KEY is NAME: keys are compared by symbol name,
so that 'type, :type and desig::type all name the same property."
  (string= (symbol-name key) (symbol-name name)))

(defun find-property (designator name)
  "The first property (key value...) of DESIGNATOR whose key is NAME, or NIL."
  (find-if (lambda (property) (property-key-p (first property) name))
           (description designator)))

(defun desig-prop-value (designator name)
  "The value of the first property NAME (a symbol, compared by name: :type or
'type) of DESIGNATOR, or NIL; NIL for a NIL DESIGNATOR, as in CRAM."
  (and designator (second (find-property designator name))))

(defun desig-prop-values (designator name)
  "The values of every property NAME of DESIGNATOR, in order."
  (and designator
       (loop for property in (description designator)
             when (property-key-p (first property) name)
               collect (second property))))

(defun property-keys (designator)
  "The keys of DESIGNATOR's properties, each once, in order."
  (remove-duplicates (mapcar #'first (description designator)) :from-end t))

(defun update-designator-properties (new-properties old-properties)
  "OLD-PROPERTIES with each of NEW-PROPERTIES in place of the properties of
the same key (added first when there was none)."
  (reduce (lambda (properties new-property)
            (cons new-property
                  (remove-if (lambda (property) (property-key-p (first property) (first new-property)))
                             properties)))
          new-properties :initial-value old-properties))

;;; Making designators

(defgeneric make-designator (type description &key parent quantifier)
  (:documentation "A new designator of TYPE (a keyword such as :location, or a
designator class) with DESCRIPTION, a list of (key value...) properties, made
with QUANTIFIER (:a, :an or :all); with PARENT, equated to it.")
  (:method ((type symbol) description &key parent (quantifier :a))
    (make-designator (find-class (designator-class-name type)) description
                     :parent parent :quantifier quantifier))
  (:method ((type class) description &key parent (quantifier :a))
    (let ((designator (make-instance type :description (check-description description)
                                          :quantifier quantifier)))
      (when parent
        (equate parent designator))
      designator)))

(defun copy-designator (designator &key new-description)
  "A new designator, not equated, of DESIGNATOR's type and quantifier with its
properties updated by NEW-DESCRIPTION (whose properties win)."
  (make-designator (class-of designator)
                   (update-designator-properties new-description (description designator))
                   :quantifier (quantifier designator)))

(defun make-effective-designator (parent &key new-properties data-object
                                               (timestamp (cpl:projection-time)))
  "A new designator of PARENT's class with NEW-PROPERTIES (by default PARENT's)
that references DATA-OBJECT since TIMESTAMP (by default the projection time).
It is not equated to PARENT yet: see `equate'."
  (let ((designator (make-designator (class-of parent)
                                     (or new-properties (description parent))
                                     :quantifier (quantifier parent))))
    (setf (slot-value designator 'data) data-object
          (slot-value designator 'timestamp) timestamp
          (slot-value designator 'effective) t)
    designator))

(defun mark-effective (designator data)
  "Record that DESIGNATOR references DATA from now on (the projection time)."
  (setf (slot-value designator 'data) data
        (slot-value designator 'effective) t)
  (unless (timestamp designator)
    (setf (slot-value designator 'timestamp) (cpl:projection-time)))
  data)

;;; Equating and chains

(defun first-desig (designator)
  "The first designator of DESIGNATOR's chain: the one every other was equated to."
  (loop for current = designator then (parent current)
        while (parent current)
        finally (return current)))

(defun current-desig (designator)
  "The youngest designator of DESIGNATOR's chain, the most current description
of its entity."
  (loop for current = designator then (successor current)
        while (successor current)
        finally (return current)))

(defun desig-equal (designator other)
  "True when DESIGNATOR and OTHER describe the same entity: they have been
equated, directly or through others."
  (and (designator-p designator) (designator-p other)
       (eq (first-desig designator) (first-desig other))))

(defun equate (parent successor)
  "Equate SUCCESSOR with PARENT: they describe the same entity, SUCCESSOR the
younger description, appended after PARENT's youngest designator (SUCCESSOR's
own chain, if it has one, goes before PARENT's).  Returns SUCCESSOR.  A
`designator-error' when they are equal already."
  (when (desig-equal parent successor)
    (error 'designator-error :designator successor
                             :description (format nil "Cannot equate ~a with ~a: they are equated already"
                                                  successor parent)))
  (let ((youngest (current-desig parent))
        (parent-first (first-desig parent))
        (successor-parent (parent successor)))
    (when successor-parent
      ;; SUCCESSOR's ancestors become the ancestors of PARENT's chain.
      (setf (slot-value successor-parent 'successor) parent-first
            (slot-value parent-first 'parent) successor-parent))
    (setf (slot-value successor 'parent) youngest
          (slot-value youngest 'successor) successor))
  successor)

(defun equated-designators (designator)
  "Every designator of DESIGNATOR's chain, from the first to the youngest."
  (loop for current = (first-desig designator) then (successor current)
        while current
        collect current))

(defun newest-effective-designator (designator)
  "The youngest designator of DESIGNATOR's chain that references something, or NIL."
  (loop for current = (current-desig designator) then (parent current)
        while current
        when (effective current)
          do (return current)))

(defun designator-solutions (designator)
  "The lazy list of DESIGNATOR's reference and those of the designators
`next-solution' gives after it, each computed as it is asked for."
  (labels ((from (current)
             (when current
               (let ((solution (handler-case (reference current)
                                 (designator-error () (return-from from nil)))))
                 (cut:lazy-cons solution
                                (handler-case (from (next-solution current))
                                  (designator-error () nil)))))))
    (from designator)))

;;; Printing, the CRAM way: #<A LOCATION (ON "CounterTop") (NAME "...")>

(defun print-property-value (value stream)
  "Print the designator property VALUE on STREAM, keywords without their colon."
  (cond ((keywordp value) (write-string (symbol-name value) stream))
        ((and (consp value) (alexandria:proper-list-p value))
         (write-char #\( stream)
         (loop for (element . rest) on value
               do (print-property-value element stream)
                  (when rest (write-char #\Space stream)))
         (write-char #\) stream))
        (t (prin1 value stream))))

(defmethod print-object ((designator designator) stream)
  (if *print-readably*
      (error 'print-not-readable :object designator)
      (progn
        (write-string "#<" stream)
        (write-string (symbol-name (quantifier designator)) stream)
        (write-char #\Space stream)
        (write-string (symbol-name (designator-type designator)) stream)
        (dolist (property (description designator))
          (write-char #\Space stream)
          (print-property-value property stream))
        (write-char #\> stream))))

(setf (documentation 'description 'function)
      "The properties of the designator DESIGNATOR, a list of (key value...) lists."
      (documentation 'quantifier 'function)
      "How the designator DESIGNATOR was written: :a, :an or :all."
      (documentation 'timestamp 'function)
      "The projection time at which the designator DESIGNATOR got its reference, or NIL."
      (documentation 'parent 'function)
      "The designator the designator DESIGNATOR was equated to, or NIL."
      (documentation 'successor 'function)
      "The designator equated to the designator DESIGNATOR next, or NIL."
      (documentation 'effective 'function)
      "True once the designator DESIGNATOR references something."
      (documentation 'designator-data 'function)
      "What the designator DESIGNATOR references, NIL while it references nothing.")
