;;;; Stamped poses, transforms and points: the geometry plus the frame it is given in and a time.

(in-package #:cram-xform.transforms)

;; Inline constructors keep the double floats unboxed on their way into a struct.
(declaim (inline %make-pose-stamped %make-transform-stamped %make-point-stamped))

(defstruct (pose-stamped (:include pose)
                         (:constructor %make-pose-stamped (frame-id stamp origin orientation))
                         (:conc-name pose-stamped-)
                         (:copier nil))
  "A pose in the frame FRAME-ID at the time STAMP (seconds).  It is a pose:
every pose function takes it.  Immutable."
  (frame-id "" :type string :read-only t)
  (stamp 0d0 :type double-float :read-only t))

(defstruct (transform-stamped (:include transform)
                              (:constructor %make-transform-stamped
                                  (frame-id child-frame-id stamp translation rotation))
                              (:conc-name transform-stamped-)
                              (:copier nil))
  "The transform from the frame FRAME-ID to the frame CHILD-FRAME-ID at the time
STAMP (seconds).  It is a transform: every transform function takes it.  Immutable."
  (frame-id "" :type string :read-only t)
  (child-frame-id "" :type string :read-only t)
  (stamp 0d0 :type double-float :read-only t))

(defstruct (point-stamped (:include 3d-vector)
                          (:constructor %make-point-stamped (frame-id stamp x y z))
                          (:conc-name point-stamped-)
                          (:copier nil))
  "A point in the frame FRAME-ID at the time STAMP (seconds).  It is a 3d-vector:
every vector function takes it.  Immutable."
  (frame-id "" :type string :read-only t)
  (stamp 0d0 :type double-float :read-only t))

;; The predicates defstruct made, documented like every exported function.
(setf (documentation 'pose-stamped-p 'function) "True when OBJECT is a pose-stamped."
      (documentation 'transform-stamped-p 'function) "True when OBJECT is a transform-stamped."
      (documentation 'point-stamped-p 'function) "True when OBJECT is a point-stamped.")

(defmethod print-object ((pose pose-stamped) stream)
  (print-transforms-object pose stream 'make-pose-stamped
                           (list (pose-stamped-frame-id pose) (pose-stamped-stamp pose)
                                 (pose-origin pose) (pose-orientation pose))))

(defmethod print-object ((transform transform-stamped) stream)
  (print-transforms-object transform stream 'make-transform-stamped
                           (list (transform-stamped-frame-id transform)
                                 (transform-stamped-child-frame-id transform)
                                 (transform-stamped-stamp transform)
                                 (transform-translation transform)
                                 (transform-rotation transform))))

(defmethod print-object ((point point-stamped) stream)
  (print-transforms-object point stream 'make-point-stamped
                           (list (point-stamped-frame-id point) (point-stamped-stamp point)
                                 (%make-3d-vector (3d-vector-x point) (3d-vector-y point)
                                                  (3d-vector-z point)))))

(defun make-pose-stamped (frame-id stamp origin orientation)
  "The pose at the 3d-vector ORIGIN turned by the quaternion ORIENTATION in the
frame FRAME-ID (a string) at the time STAMP (a real, seconds)."
  (declare (type string frame-id) (type real stamp)
           (type 3d-vector origin) (type quaternion orientation))
  (%make-pose-stamped frame-id (float stamp 1d0) origin orientation))

(defun make-transform-stamped (frame-id child-frame-id stamp translation rotation)
  "The transform from the frame FRAME-ID to the frame CHILD-FRAME-ID (strings)
at the time STAMP (a real, seconds) that rotates by ROTATION and then
translates by TRANSLATION."
  (declare (type string frame-id child-frame-id) (type real stamp)
           (type 3d-vector translation) (type quaternion rotation))
  (%make-transform-stamped frame-id child-frame-id (float stamp 1d0) translation rotation))

(defun make-point-stamped (frame-id stamp point)
  "The 3d-vector POINT in the frame FRAME-ID (a string) at the time STAMP
(a real, seconds)."
  (declare (type string frame-id) (type real stamp) (type 3d-vector point))
  (%make-point-stamped frame-id (float stamp 1d0)
                       (3d-vector-x point) (3d-vector-y point) (3d-vector-z point)))

(defun frame-id (stamped)
  "The frame the pose-stamped, transform-stamped or point-stamped STAMPED is
given in (for a transform, the parent frame)."
  (etypecase stamped
    (pose-stamped (pose-stamped-frame-id stamped))
    (transform-stamped (transform-stamped-frame-id stamped))
    (point-stamped (point-stamped-frame-id stamped))))

(defun child-frame-id (transform)
  "The frame the transform-stamped TRANSFORM leads to."
  (transform-stamped-child-frame-id transform))

(defun stamp (stamped)
  "The time, in seconds, of the pose-stamped, transform-stamped or point-stamped
STAMPED."
  (etypecase stamped
    (pose-stamped (pose-stamped-stamp stamped))
    (transform-stamped (transform-stamped-stamp stamped))
    (point-stamped (point-stamped-stamp stamped))))

(defmethod copy-pose ((pose pose-stamped) &key (origin (pose-origin pose))
                                               (orientation (pose-orientation pose)))
  (%make-pose-stamped (pose-stamped-frame-id pose) (pose-stamped-stamp pose)
                      origin orientation))

(defmethod copy-transform ((transform transform-stamped)
                           &key (translation (transform-translation transform))
                                (rotation (transform-rotation transform)))
  (%make-transform-stamped (transform-stamped-frame-id transform)
                           (transform-stamped-child-frame-id transform)
                           (transform-stamped-stamp transform)
                           translation rotation))

(defun copy-pose-stamped (pose &key (frame-id (pose-stamped-frame-id pose))
                                    (stamp (pose-stamped-stamp pose))
                                    (origin (pose-origin pose))
                                    (orientation (pose-orientation pose)))
  "A new pose-stamped equal to the pose-stamped POSE except for the FRAME-ID,
STAMP, ORIGIN and ORIENTATION given."
  (make-pose-stamped frame-id stamp origin orientation))

(defun pose->pose-stamped (frame-id stamp pose)
  "The pose POSE stamped with the frame FRAME-ID and the time STAMP."
  (declare (type pose pose))
  (make-pose-stamped frame-id stamp (pose-origin pose) (pose-orientation pose)))

(defun pose-stamped->pose (pose)
  "The plain pose of the pose-stamped POSE, without frame and stamp."
  (declare (type pose pose))
  (%make-pose (pose-origin pose) (pose-orientation pose)))

(defun transform->transform-stamped (frame-id child-frame-id stamp transform)
  "The transform TRANSFORM stamped as leading from FRAME-ID to CHILD-FRAME-ID at
the time STAMP."
  (declare (type transform transform))
  (make-transform-stamped frame-id child-frame-id stamp
                          (transform-translation transform) (transform-rotation transform)))

(defun transform-stamped->transform (transform)
  "The plain transform of the transform-stamped TRANSFORM, without frames and stamp."
  (declare (type transform transform))
  (%make-transform (transform-translation transform) (transform-rotation transform)))

(defun pose-stamped->transform-stamped (pose child-frame-id)
  "The transform from the frame of the pose-stamped POSE to the frame
CHILD-FRAME-ID whose origin and axes POSE describes."
  (declare (type pose-stamped pose))
  (make-transform-stamped (pose-stamped-frame-id pose) child-frame-id
                          (pose-stamped-stamp pose)
                          (pose-origin pose) (pose-orientation pose)))

(defun transform-stamped->pose-stamped (transform)
  "The pose, in the parent frame of the transform-stamped TRANSFORM, of its child frame."
  (declare (type transform-stamped transform))
  (make-pose-stamped (transform-stamped-frame-id transform) (transform-stamped-stamp transform)
                     (transform-translation transform) (transform-rotation transform)))
