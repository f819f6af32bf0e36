;;;; Object designators: objects described by properties, resolved by perception into timestamped poses.

(in-package #:cram-xform.designators)

;;; An object designator is resolved from outside (perception, or a plan that
;;; knows where it put the object): `resolve-object-designator' equates a new,
;;; effective designator to it whose data is an `object-designator-data' with
;;; the object's name, type and pose, stamped with the projection time.  Each
;;; later resolution (the object was seen again, or moved) adds another, so
;;; the chain holds the object's poses over time: `object-pose-at' answers
;;; where the object was at a given time.

(defclass object-designator-data ()
  ((name :initarg :name :initform nil :reader object-identifier
         :documentation "The object's name in the world, a keyword such as :cup-1.")
   (type :initarg :type :initform nil :reader object-type
         :documentation "The object's type, a keyword such as :cup.")
   (pose :initarg :pose :initform nil :reader object-pose
         :documentation "The object's pose, a cl-tf pose-stamped."))
  (:documentation "What an object designator references: the object's name,
type and pose."))

(defmethod print-object ((data object-designator-data) stream)
  (print-unreadable-object (data stream :type t)
    (format stream "~s~@[ ~s~]" (object-identifier data) (object-type data))))

(defclass object-designator (designator) ()
  (:documentation "A designator of an object, as (an object (type cup))."))

(register-designator-class :object 'object-designator)

(defmethod reference ((designator object-designator))
  (let ((effective (if (effective designator)
                       designator
                       (newest-effective-designator designator))))
    (if effective
        (designator-data effective)
        (error 'designator-error
               :designator designator
               :description "The object designator does not reference an object yet (nothing perceived it)"))))

(defmethod next-solution ((designator object-designator))
  (successor designator))

(defun resolve-object-designator (designator &key name type pose
                                               (timestamp (cpl:projection-time)))
  "Record that the object DESIGNATOR describes is the world's object NAME of
TYPE (by default DESIGNATOR's type property), at POSE (a cl-tf pose-stamped)
since TIMESTAMP (by default the projection time): a new effective designator,
with DESIGNATOR's properties and (name NAME), equated to DESIGNATOR.  Returns
the new designator, now DESIGNATOR's current one.  Perception calls this when
it sees the object, and so does whatever moves it."
  (check-type designator object-designator)
  (let* ((type (or type (desig-prop-value designator :type)))
         (properties (if name
                         (update-designator-properties `((:name ,name)) (description designator))
                         (description designator)))
         (data (make-instance 'object-designator-data :name name :type type :pose pose))
         (resolved (make-effective-designator designator :new-properties properties
                                                         :data-object data
                                                         :timestamp timestamp)))
    (equate designator resolved)))

(defun designator-pose-history (designator)
  "The poses the chain of the object DESIGNATOR recorded, as a list of
(timestamp . pose), oldest first."
  (loop for current in (equated-designators designator)
        for data = (designator-data current)
        when (and (effective current) (typep data 'object-designator-data))
          collect (cons (timestamp current) (object-pose data))))

(defun object-pose-at (designator time)
  "The pose of the object DESIGNATOR describes at the projection time TIME:
the one its chain recorded last at or before TIME, or NIL when it recorded
none by then."
  (let ((pose nil)
        (pose-time nil))
    (loop for (timestamp . recorded) in (designator-pose-history designator)
          when (and (<= timestamp time) (or (null pose-time) (>= timestamp pose-time)))
            do (setf pose recorded
                     pose-time timestamp))
    pose))

(defun object-designator-name (designator)
  "The name of the world object the object DESIGNATOR references, or its name
property when it references nothing yet; NIL when neither is known."
  (let ((effective (newest-effective-designator designator)))
    (or (and effective
             (typep (designator-data effective) 'object-designator-data)
             (object-identifier (designator-data effective)))
        (desig-prop-value (current-desig designator) :name))))

(setf (documentation 'object-identifier 'function)
      "The world name of the object the object designator data DATA describes."
      (documentation 'object-type 'function)
      "The type of the object the object designator data DATA describes."
      (documentation 'object-pose 'function)
      "The pose (a cl-tf pose-stamped) of the object the object designator data DATA describes.")
