;;;; The conditions of the world layer: unknown objects, links and joints, refused objects and attachments.

(in-package #:cram-xform.world)

(define-condition world-error (error)
  ((message :initarg :message :initform "" :reader world-error-message
            :documentation "What was wrong."))
  (:report (lambda (condition stream)
             (write-string (world-error-message condition) stream)))
  (:documentation "A request to the projection world that cannot be done."))

(define-condition unknown-object-error (world-error)
  ((name :initarg :name :reader unknown-object-error-name
         :documentation "The object name that was looked for."))
  (:report (lambda (condition stream)
             (format stream "The world has no object named ~s." (unknown-object-error-name condition))))
  (:documentation "An object name that no object of the world has."))

(define-condition object-exists-error (world-error)
  ((name :initarg :name :reader object-exists-error-name
         :documentation "The name already taken."))
  (:report (lambda (condition stream)
             (format stream "The world already has an object named ~s."
                     (object-exists-error-name condition))))
  (:documentation "An object added under a name another object of the world has."))

(define-condition unknown-link-error (world-error)
  ((object :initarg :object :reader unknown-link-error-object
           :documentation "The name of the object looked in.")
   (link :initarg :link :reader unknown-link-error-link
         :documentation "The link name that was looked for."))
  (:report (lambda (condition stream)
             (format stream "The object ~s has no link named ~s."
                     (unknown-link-error-object condition) (unknown-link-error-link condition))))
  (:documentation "A link name that the URDF object does not have."))

(define-condition joint-error (world-error)
  ((object :initarg :object :reader joint-error-object
           :documentation "The name of the object looked in.")
   (joint :initarg :joint :reader joint-error-joint
          :documentation "The joint name."))
  (:report (lambda (condition stream)
             (format stream "Joint ~s of the object ~s: ~a" (joint-error-joint condition)
                     (joint-error-object condition) (world-error-message condition))))
  (:documentation "A joint that cannot be read or set as asked."))

(define-condition unknown-joint-error (joint-error) ()
  (:report (lambda (condition stream)
             (format stream "The object ~s has no joint named ~s."
                     (joint-error-object condition) (joint-error-joint condition))))
  (:documentation "A joint name that the URDF object does not have."))

(define-condition attachment-error (world-error) ()
  (:documentation "An attachment that would make an object follow itself, or
one that does not exist."))

(defun world-error (format-control &rest arguments)
  "Signal a `world-error' with the message of FORMAT-CONTROL and ARGUMENTS."
  (error 'world-error :message (apply #'format nil format-control arguments)))

(setf (documentation 'world-error-message 'function) "What was wrong, as a string."
      (documentation 'unknown-object-error-name 'function) "The object name looked for."
      (documentation 'object-exists-error-name 'function) "The name already taken."
      (documentation 'unknown-link-error-object 'function) "The name of the object looked in."
      (documentation 'unknown-link-error-link 'function) "The link name looked for."
      (documentation 'joint-error-object 'function) "The name of the object of the joint."
      (documentation 'joint-error-joint 'function) "The joint's name.")
