;;;; Attachments: an object follows an object or a link of one (a cup in a gripper, a cup on a tray) until detached.

(in-package #:cram-xform.world)

;;; An attached object keeps its pose relative to its parent's frame (the
;;; parent's pose, or one of its links' poses) and becomes kinematic, so that
;;; gravity does not pull it away between the parent's moves (the thesis sets
;;; the mass of a tray's objects to zero for the same reason).  Attachments
;;; chain: a cup on a tray in a gripper follows the gripper.

(defgeneric attachment-frame (parent link)
  (:documentation "The cl-tf pose of the frame objects attached to PARENT at LINK
(NIL: PARENT itself) follow.")
  (:method ((parent object) link)
    (when link
      (error 'unknown-link-error :object (name parent) :link link))
    (pose parent)))

(defun attachment-ancestor-p (object candidate)
  "True when OBJECT follows CANDIDATE, directly or through other attachments."
  (loop for attachment = (object-attachment object)
          then (object-attachment (attachment-parent attachment))
        while attachment
        thereis (eq candidate (attachment-parent attachment))))

(defun set-attached-kinds (object attached)
  "Make OBJECT's dynamic bodies kinematic when ATTACHED, else give them their own kinds back."
  (loop for body across (object-bodies object)
        for spec in (body-specs object)
        when (eq :dynamic (body-spec-kind spec))
          do (setf (ffi:body-kind body) (if attached :kinematic :dynamic))))

(defun attach-object (parent object &key link)
  "Make OBJECT follow PARENT (objects or names in the current world), or PARENT's
link LINK, until detached, as CRAM's btr:attach-object.  An object attached
elsewhere is moved to PARENT.  Returns OBJECT."
  (let* ((parent (find-object parent))
         (object (find-object object (world parent))))
    (when (or (eq parent object) (attachment-ancestor-p parent object))
      (error 'attachment-error
             :message (format nil "Cannot attach ~s to ~s: ~s would follow itself."
                              (name object) (name parent) (name object))))
    (let ((frame (attachment-frame parent link)))
      (when (object-attachment object)
        (detach-object (attachment-parent (object-attachment object)) object))
      (setf (object-attachment object)
            (make-attachment parent link (relative-pose frame (pose object))))
      (pushnew (name object) (attached-objects parent) :test #'equal)
      (set-attached-kinds object t))
    object))

(defun detach-object (parent object)
  "Make OBJECT stop following PARENT (objects or names); its bodies get their own
kinds back.  Returns true when it was attached to PARENT."
  (let* ((parent (find-object parent))
         (object (find-object object (world parent)))
         (attachment (object-attachment object)))
    (when (and attachment (eq parent (attachment-parent attachment)))
      (setf (object-attachment object) nil
            (attached-objects parent) (remove (name object) (attached-objects parent)
                                              :test #'equal))
      (set-attached-kinds object nil)
      t)))

(defun detach-all-objects (parent)
  "Detach every object attached to PARENT (an object or a name)."
  (let ((parent (find-object parent)))
    (dolist (name (attached-objects parent))
      (detach-object parent (find-object name (world parent))))))

(defun object-attached (parent object)
  "True when OBJECT follows PARENT (objects or names): the link it follows, or T."
  (let* ((parent (find-object parent))
         (attachment (object-attachment (find-object object (world parent)))))
    (when (and attachment (eq parent (attachment-parent attachment)))
      (or (attachment-link attachment) t))))

(defun move-attached-objects (parent)
  "Put every object attached to PARENT where its attachment holds it, and so on down."
  (let ((frames '()))
    (dolist (name (attached-objects parent))
      (let* ((object (find-object name (world parent)))
             (attachment (object-attachment object))
             (link (attachment-link attachment))
             (frame (or (cdr (assoc link frames :test #'equal))
                        (let ((frame (attachment-frame parent link)))
                          (push (cons link frame) frames)
                          frame))))
        (place-object object (pose-in-frame frame (attachment-offset attachment)))
        (move-attached-objects object)))))

(defun remember-attachment-offset (object)
  "Make OBJECT's attachment hold it where it is now."
  (let ((attachment (object-attachment object)))
    (setf (attachment-offset attachment)
          (relative-pose (attachment-frame (attachment-parent attachment)
                                           (attachment-link attachment))
                         (pose object)))))
