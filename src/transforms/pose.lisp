;;;; Poses (an origin and an orientation): conversions, transforming, distances, interpolation.

(in-package #:cram-xform.transforms)

;; An inline constructor keeps the double floats unboxed on their way into the struct.
(declaim (inline %make-pose))

(defstruct (pose (:constructor %make-pose (origin orientation))
                 (:conc-name pose-)
                 (:copier nil))
  "Where a thing is and how it is turned: a position and a rotation.  Immutable."
  (origin (make-identity-vector) :type 3d-vector :read-only t)
  (orientation (make-identity-rotation) :type quaternion :read-only t))

(defmethod print-object ((pose pose) stream)
  (print-transforms-object pose stream 'make-pose
                           (list (pose-origin pose) (pose-orientation pose))))

(defmethod make-load-form ((pose pose) &optional environment)
  (make-load-form-saving-slots pose :environment environment))

(setf (documentation 'pose-p 'function)
      "True when OBJECT is a pose (a pose-stamped is one too).")

(declaim (inline make-pose origin orientation pose->transform transform->pose))

(defun make-pose (origin orientation)
  "The pose at the 3d-vector ORIGIN turned by the quaternion ORIENTATION."
  (declare (type 3d-vector origin) (type quaternion orientation))
  (%make-pose origin orientation))

(defun make-identity-pose ()
  "The pose at the origin, not turned."
  (%make-pose (make-identity-vector) (make-identity-rotation)))

(defgeneric copy-pose (pose &key origin orientation)
  (:documentation "A new pose equal to POSE except for the ORIGIN and ORIENTATION
given; a stamped pose stays stamped, with its frame and stamp.")
  (:method ((pose pose) &key (origin (pose-origin pose))
                             (orientation (pose-orientation pose)))
    (make-pose origin orientation)))

(defun origin (pose)
  "The position of POSE, a 3d-vector."
  (pose-origin pose))

(defun orientation (pose)
  "The orientation of POSE, a quaternion."
  (pose-orientation pose))

(defun pose->transform (pose)
  "The transform from the frame POSE is given in to the frame POSE describes."
  (declare (type pose pose))
  (%make-transform (pose-origin pose) (pose-orientation pose)))

(defun transform->pose (transform)
  "The pose of the frame TRANSFORM leads to, in the frame it starts from."
  (declare (type transform transform))
  (%make-pose (transform-translation transform) (transform-rotation transform)))

(defun transform-pose (transform pose)
  "POSE, given in the child frame of TRANSFORM, expressed in its parent frame.
The result is a plain pose: a stamped pose's frame is not known here."
  (declare (type transform transform) (type pose pose))
  (%make-pose (transform-point transform (pose-origin pose))
              (%q* (transform-rotation transform) (pose-orientation pose))))

(defun pose-distance (a b)
  "The Euclidean distance between the origins of the poses A and B."
  (declare (type pose a b))
  (v-dist (pose-origin a) (pose-origin b)))

(defun planar-pose-distance (a b)
  "The distance between the origins of the poses A and B in the XY plane, the
distance a mobile base travels between them."
  (declare (type pose a b))
  (planar-distance (pose-origin a) (pose-origin b)))

(defun interpolate-pose (a b ratio)
  "The pose RATIO of the way from the pose A to the pose B: the origin linearly,
the orientation by `slerp'."
  (declare (type pose a b) (type real ratio))
  (%make-pose (interpolate-vector (pose-origin a) (pose-origin b) ratio)
              (slerp (pose-orientation a) (pose-orientation b) ratio)))

(defun pose= (a b &optional (distance-tolerance 1d-9) (angle-tolerance 1d-9))
  "True when the poses A and B lie within DISTANCE-TOLERANCE (metres, per
coordinate) and are turned within ANGLE-TOLERANCE (radians) of each other."
  (declare (type pose a b))
  (and (v= (pose-origin a) (pose-origin b) distance-tolerance)
       (q= (pose-orientation a) (pose-orientation b) angle-tolerance)))

(defun pose->list (pose)
  "POSE as the list (x y z qx qy qz qw), the C API's layout."
  (declare (type pose pose))
  (transform->list (pose->transform pose)))

(defun list->pose (list)
  "The pose of LIST, seven reals (x y z qx qy qz qw) as `pose->list' makes."
  (unless (and (alexandria:proper-list-p list) (= (length list) 7) (every #'realp list))
    (transforms-error "list->pose: ~s is not a list of seven reals (x y z qx qy qz qw)."
                      list))
  (destructuring-bind (x y z qx qy qz qw) list
    (%make-pose (make-3d-vector x y z) (make-quaternion qx qy qz qw))))
