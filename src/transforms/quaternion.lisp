;;;; Quaternions as rotations: products, inverses, axis-angle and Euler angles, slerp.

(in-package #:cram-xform.transforms)

;; An inline constructor keeps the double floats unboxed on their way into the struct.
(declaim (inline %make-quaternion))

(defstruct (quaternion (:constructor %make-quaternion (x y z w))
                       (:conc-name quaternion-)
                       (:copier nil))
  "A rotation as the quaternion w + xi + yj + zk: four double floats.  Immutable."
  (x 0d0 :type double-float :read-only t)
  (y 0d0 :type double-float :read-only t)
  (z 0d0 :type double-float :read-only t)
  (w 1d0 :type double-float :read-only t))

(defmethod print-object ((quaternion quaternion) stream)
  (print-transforms-object quaternion stream 'make-quaternion
                           (list (quaternion-x quaternion) (quaternion-y quaternion)
                                 (quaternion-z quaternion) (quaternion-w quaternion))))

(defmethod make-load-form ((quaternion quaternion) &optional environment)
  (make-load-form-saving-slots quaternion :environment environment))

(setf (documentation 'quaternion-p 'function) "True when OBJECT is a quaternion.")

(declaim (inline make-quaternion make-identity-rotation q-dot q-norm %q* q-inv
                 rotated-coordinates rotate))

(defun make-quaternion (x y z w)
  "The quaternion W + Xi + Yj + Zk; any reals, stored as double floats.  It is
not normalized: see `normalize'."
  (%make-quaternion (float x 1d0) (float y 1d0) (float z 1d0) (float w 1d0)))

(defun make-identity-rotation ()
  "The quaternion of no rotation, (0 0 0 1)."
  (%make-quaternion 0d0 0d0 0d0 1d0))

(defun copy-quaternion (quaternion &key (x (quaternion-x quaternion))
                                        (y (quaternion-y quaternion))
                                        (z (quaternion-z quaternion))
                                        (w (quaternion-w quaternion)))
  "A new quaternion equal to QUATERNION except for the components X, Y, Z and W given."
  (make-quaternion x y z w))

(defun q-dot (a b)
  "The four-dimensional dot product of the quaternions A and B."
  (declare (type quaternion a b))
  (+ (* (quaternion-x a) (quaternion-x b)) (* (quaternion-y a) (quaternion-y b))
     (* (quaternion-z a) (quaternion-z b)) (* (quaternion-w a) (quaternion-w b))))

(defun q-norm (quaternion)
  "The length of QUATERNION; 1 for a rotation."
  (declare (type quaternion quaternion))
  (sqrt (the (double-float 0d0) (q-dot quaternion quaternion))))

(defun normalize (quaternion)
  "QUATERNION scaled to length 1, so that it is a rotation.  The zero quaternion
is none: a `transforms-error'."
  (declare (type quaternion quaternion))
  (let ((norm (q-norm quaternion)))
    (when (zerop norm)
      (transforms-error "normalize: the zero quaternion ~a is no rotation." quaternion))
    (let ((scale (/ norm)))
      (%make-quaternion (* scale (quaternion-x quaternion)) (* scale (quaternion-y quaternion))
                        (* scale (quaternion-z quaternion)) (* scale (quaternion-w quaternion))))))

(defun %q* (a b)
  "The Hamilton product A B of two quaternions."
  (declare (type quaternion a b))
  (let ((ax (quaternion-x a)) (ay (quaternion-y a)) (az (quaternion-z a)) (aw (quaternion-w a))
        (bx (quaternion-x b)) (by (quaternion-y b)) (bz (quaternion-z b)) (bw (quaternion-w b)))
    (%make-quaternion (+ (* aw bx) (* ax bw) (* ay bz) (- (* az by)))
                      (+ (* aw by) (- (* ax bz)) (* ay bw) (* az bx))
                      (+ (* aw bz) (* ax by) (- (* ay bx)) (* az bw))
                      (- (* aw bw) (* ax bx) (* ay by) (* az bz)))))

(defun q* (quaternion &rest more-quaternions)
  "The product of QUATERNION and MORE-QUATERNIONS, left to right: (q* a b) is
the rotation b followed by the rotation a, as in CRAM."
  (declare (type quaternion quaternion))
  (let ((product quaternion))
    (dolist (next more-quaternions product)
      (setf product (%q* product next)))))

(define-compiler-macro q* (&whole form quaternion &rest more-quaternions)
  (if (null more-quaternions)
      form
      (reduce (lambda (product next) `(%q* ,product ,next))
              more-quaternions :initial-value quaternion)))

(defun q-inv (quaternion)
  "The inverse of QUATERNION: its conjugate divided by its squared norm, so that
(q* q (q-inv q)) is the identity even for a quaternion that is not normalized."
  (declare (type quaternion quaternion))
  (let ((squared-norm (q-dot quaternion quaternion)))
    (when (zerop squared-norm)
      (transforms-error "q-inv: the zero quaternion ~a has no inverse." quaternion))
    (let ((scale (/ squared-norm)))
      (%make-quaternion (- (* scale (quaternion-x quaternion)))
                        (- (* scale (quaternion-y quaternion)))
                        (- (* scale (quaternion-z quaternion)))
                        (* scale (quaternion-w quaternion))))))

(defun rotated-coordinates (quaternion x y z)
  "The coordinates, as three values, of the vector (X Y Z) rotated by
QUATERNION (which need not be normalized: only its direction counts)."
  (declare (type quaternion quaternion) (type double-float x y z))
  ;; v' = v + 2/|q|^2 (w (u x v) + u x (u x v)), u the vector part: q v q^-1
  ;; without building the intermediate quaternions.
  (let* ((qx (quaternion-x quaternion)) (qy (quaternion-y quaternion))
         (qz (quaternion-z quaternion)) (qw (quaternion-w quaternion))
         (squared-norm (+ (* qx qx) (* qy qy) (* qz qz) (* qw qw))))
    (when (zerop squared-norm)
      (transforms-error "rotate: the zero quaternion ~a is no rotation." quaternion))
    (let* ((scale (/ 2d0 squared-norm))
           (cx (- (* qy z) (* qz y)))
           (cy (- (* qz x) (* qx z)))
           (cz (- (* qx y) (* qy x)))
           (tx (+ (* qw cx) (- (* qy cz) (* qz cy))))
           (ty (+ (* qw cy) (- (* qz cx) (* qx cz))))
           (tz (+ (* qw cz) (- (* qx cy) (* qy cx)))))
      (values (+ x (* scale tx)) (+ y (* scale ty)) (+ z (* scale tz))))))

(defun rotate (quaternion vector)
  "VECTOR rotated by QUATERNION (which need not be normalized: only its
direction counts)."
  (declare (type quaternion quaternion) (type 3d-vector vector))
  (multiple-value-bind (x y z)
      (rotated-coordinates quaternion (3d-vector-x vector) (3d-vector-y vector)
                           (3d-vector-z vector))
    (%make-3d-vector x y z)))

(defun axis-angle->quaternion (axis angle)
  "The rotation by ANGLE radians about the 3d-vector AXIS (any non-zero length)."
  (declare (type 3d-vector axis) (type real angle))
  (let ((norm (v-norm axis)))
    (when (zerop norm)
      (transforms-error "axis-angle->quaternion: the zero vector ~a is no axis." axis))
    (let* ((half-angle (* 0.5d0 (float angle 1d0)))
           (scale (/ (sin half-angle) norm)))
      (%make-quaternion (* scale (3d-vector-x axis)) (* scale (3d-vector-y axis))
                        (* scale (3d-vector-z axis)) (cos half-angle)))))

(defun quaternion->axis-angle (quaternion)
  "The rotation QUATERNION as two values: a unit axis (a 3d-vector) and an angle
in radians in [0, pi].  No rotation has the axis (1 0 0) and the angle 0."
  (declare (type quaternion quaternion))
  (let* ((quaternion (if (minusp (quaternion-w quaternion))
                         (%make-quaternion (- (quaternion-x quaternion))
                                           (- (quaternion-y quaternion))
                                           (- (quaternion-z quaternion))
                                           (- (quaternion-w quaternion)))
                         quaternion))
         (x (quaternion-x quaternion)) (y (quaternion-y quaternion))
         (z (quaternion-z quaternion))
         (sine (sqrt (the (double-float 0d0) (+ (* x x) (* y y) (* z z))))))
    (if (zerop sine)
        (values (%make-3d-vector 1d0 0d0 0d0) 0d0)
        (values (%make-3d-vector (/ x sine) (/ y sine) (/ z sine))
                (* 2d0 (atan sine (quaternion-w quaternion)))))))

(defun euler->quaternion (&key (ax 0d0) (ay 0d0) (az 0d0))
  "The rotation by the Euler angles AX (roll, about x), AY (pitch, about y) and
AZ (yaw, about z), in radians, about the fixed axes in that order: the rotation
about x first, then about y, then about z, as in CRAM and ROS."
  (declare (type real ax ay az))
  (let* ((half-roll (* 0.5d0 (float ax 1d0)))
         (half-pitch (* 0.5d0 (float ay 1d0)))
         (half-yaw (* 0.5d0 (float az 1d0)))
         (sr (sin half-roll)) (cr (cos half-roll))
         (sp (sin half-pitch)) (cp (cos half-pitch))
         (sy (sin half-yaw)) (cy (cos half-yaw)))
    (%make-quaternion (- (* sr cp cy) (* cr sp sy))
                      (+ (* cr sp cy) (* sr cp sy))
                      (- (* cr cp sy) (* sr sp cy))
                      (+ (* cr cp cy) (* sr sp sy)))))

(defun quaternion->euler (quaternion &key just-values)
  "The Euler angles of the rotation QUATERNION in the convention of
`euler->quaternion': the property list (:ax roll :ay pitch :az yaw), or with
JUST-VALUES the list (roll pitch yaw).  Pitch is in [-pi/2, pi/2]."
  (declare (type quaternion quaternion))
  (let* ((quaternion (normalize quaternion))
         (x (quaternion-x quaternion)) (y (quaternion-y quaternion))
         (z (quaternion-z quaternion)) (w (quaternion-w quaternion))
         (roll (atan (* 2d0 (+ (* w x) (* y z))) (- 1d0 (* 2d0 (+ (* x x) (* y y))))))
         (pitch (asin (max -1d0 (min 1d0 (* 2d0 (- (* w y) (* z x)))))))
         (yaw (atan (* 2d0 (+ (* w z) (* x y))) (- 1d0 (* 2d0 (+ (* y y) (* z z)))))))
    (if just-values
        (list roll pitch yaw)
        (list :ax roll :ay pitch :az yaw))))

(defun angle-between-quaternions (a b)
  "The angle in radians, in [0, pi], of the rotation that turns the rotation A
into the rotation B, and as second value that rotation's axis."
  (declare (type quaternion a b))
  (multiple-value-bind (axis angle) (quaternion->axis-angle (%q* (q-inv a) b))
    (values angle axis)))

(defun slerp (a b ratio)
  "The rotation RATIO of the way from the rotation A to the rotation B along the
shorter arc, at constant angular speed: A at 0, B at 1."
  (declare (type quaternion a b) (type real ratio))
  (let* ((ratio (float ratio 1d0))
         (a (normalize a))
         (b (normalize b))
         (cosine (q-dot a b))
         ;; q and -q are the same rotation: going towards -b when a . b < 0 takes
         ;; the shorter way round.
         (sign (if (minusp cosine) -1d0 1d0))
         (cosine (abs cosine)))
    (multiple-value-bind (weight-a weight-b)
        (if (> cosine 0.9999d0)
            ;; Nearly equal: the sine below vanishes, and the straight line
            ;; between them is as good as the arc.
            (values (- 1d0 ratio) ratio)
            (let* ((angle (acos cosine))
                   (sine (sin angle)))
              (values (/ (sin (* (- 1d0 ratio) angle)) sine)
                      (/ (sin (* ratio angle)) sine))))
      (let ((weight-b (* sign weight-b)))
        (normalize
         (%make-quaternion
          (+ (* weight-a (quaternion-x a)) (* weight-b (quaternion-x b)))
          (+ (* weight-a (quaternion-y a)) (* weight-b (quaternion-y b)))
          (+ (* weight-a (quaternion-z a)) (* weight-b (quaternion-z b)))
          (+ (* weight-a (quaternion-w a)) (* weight-b (quaternion-w b)))))))))

(defun q= (a b &optional (tolerance 1d-9))
  "True when the quaternions A and B are the same rotation up to TOLERANCE
radians; q and -q are the same rotation."
  (declare (type quaternion a b) (type real tolerance))
  (<= (angle-between-quaternions a b) (float tolerance 1d0)))

(defun normalize-angle (angle)
  "ANGLE, in radians, brought into (-pi, pi]."
  (declare (type real angle))
  (let* ((angle (float angle 1d0))
         (wrapped (- angle (* 2d0 pi (fround angle (* 2d0 pi))))))
    (if (<= wrapped (- pi)) (+ wrapped (* 2d0 pi)) wrapped)))

(defun quaternion->matrix (quaternion)
  "The 3x3 rotation matrix, a (simple-array double-float (3 3)), of the rotation
QUATERNION."
  (declare (type quaternion quaternion))
  (let* ((quaternion (normalize quaternion))
         (x (quaternion-x quaternion)) (y (quaternion-y quaternion))
         (z (quaternion-z quaternion)) (w (quaternion-w quaternion))
         (matrix (make-array '(3 3) :element-type 'double-float)))
    (setf (aref matrix 0 0) (- 1d0 (* 2d0 (+ (* y y) (* z z))))
          (aref matrix 0 1) (* 2d0 (- (* x y) (* z w)))
          (aref matrix 0 2) (* 2d0 (+ (* x z) (* y w)))
          (aref matrix 1 0) (* 2d0 (+ (* x y) (* z w)))
          (aref matrix 1 1) (- 1d0 (* 2d0 (+ (* x x) (* z z))))
          (aref matrix 1 2) (* 2d0 (- (* y z) (* x w)))
          (aref matrix 2 0) (* 2d0 (- (* x z) (* y w)))
          (aref matrix 2 1) (* 2d0 (+ (* y z) (* x w)))
          (aref matrix 2 2) (- 1d0 (* 2d0 (+ (* x x) (* y y)))))
    matrix))

(defun matrix->quaternion (matrix)
  "The rotation whose matrix is the upper left 3x3 block of the 2D array MATRIX
of reals (a 3x3 rotation matrix or a 4x4 homogeneous transform)."
  (declare (type (array * (* *)) matrix))
  (unless (and (>= (array-dimension matrix 0) 3) (>= (array-dimension matrix 1) 3))
    (transforms-error "matrix->quaternion: ~a is smaller than 3x3." matrix))
  (flet ((m (row column) (float (aref matrix row column) 1d0)))
    ;; Shepperd's method: divide by the largest of the four candidates, so that
    ;; no rotation angle loses precision.
    (let ((trace (+ (m 0 0) (m 1 1) (m 2 2))))
      (normalize
       (cond ((> trace 0d0)
              (let ((s (* 2d0 (sqrt (the (double-float 0d0) (+ 1d0 trace))))))
                (%make-quaternion (/ (- (m 2 1) (m 1 2)) s) (/ (- (m 0 2) (m 2 0)) s)
                                  (/ (- (m 1 0) (m 0 1)) s) (* 0.25d0 s))))
             ((and (> (m 0 0) (m 1 1)) (> (m 0 0) (m 2 2)))
              (let ((s (* 2d0 (sqrt (max 0d0 (- (+ 1d0 (m 0 0)) (m 1 1) (m 2 2)))))))
                (%make-quaternion (* 0.25d0 s) (/ (+ (m 0 1) (m 1 0)) s)
                                  (/ (+ (m 0 2) (m 2 0)) s) (/ (- (m 2 1) (m 1 2)) s))))
             ((> (m 1 1) (m 2 2))
              (let ((s (* 2d0 (sqrt (max 0d0 (- (+ 1d0 (m 1 1)) (m 0 0) (m 2 2)))))))
                (%make-quaternion (/ (+ (m 0 1) (m 1 0)) s) (* 0.25d0 s)
                                  (/ (+ (m 1 2) (m 2 1)) s) (/ (- (m 0 2) (m 2 0)) s))))
             (t
              (let ((s (* 2d0 (sqrt (max 0d0 (- (+ 1d0 (m 2 2)) (m 0 0) (m 1 1)))))))
                (%make-quaternion (/ (+ (m 0 2) (m 2 0)) s) (/ (+ (m 1 2) (m 2 1)) s)
                                  (* 0.25d0 s) (/ (- (m 1 0) (m 0 1)) s)))))))))
