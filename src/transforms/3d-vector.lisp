;;;; 3D vectors (points and directions) and their arithmetic.

(in-package #:cram-xform.transforms)

;; An inline constructor keeps the double floats unboxed on their way into the struct.
(declaim (inline %make-3d-vector))

(defstruct (3d-vector (:constructor %make-3d-vector (x y z))
                      (:conc-name 3d-vector-)
                      (:copier nil))
  "A point or a direction in space: three double floats.  Immutable."
  (x 0d0 :type double-float :read-only t)
  (y 0d0 :type double-float :read-only t)
  (z 0d0 :type double-float :read-only t))

(defmethod print-object ((vector 3d-vector) stream)
  (print-transforms-object vector stream 'make-3d-vector
                           (list (3d-vector-x vector) (3d-vector-y vector)
                                 (3d-vector-z vector))))

(defmethod make-load-form ((vector 3d-vector) &optional environment)
  (make-load-form-saving-slots vector :environment environment))

(setf (documentation '3d-vector-p 'function)
      "True when OBJECT is a 3d-vector (a point-stamped is one too).")

(declaim (inline make-3d-vector make-identity-vector))

(defun make-3d-vector (x y z)
  "The vector (X Y Z); any reals, stored as double floats."
  (%make-3d-vector (float x 1d0) (float y 1d0) (float z 1d0)))

(defun make-identity-vector ()
  "The zero vector (0 0 0)."
  (%make-3d-vector 0d0 0d0 0d0))

(defun copy-3d-vector (vector &key (x (3d-vector-x vector)) (y (3d-vector-y vector))
                                   (z (3d-vector-z vector)))
  "A new vector equal to VECTOR except for the coordinates X, Y and Z given."
  (make-3d-vector x y z))

(declaim (inline v+ v- v* v*-pairwise v-inv dot-product cross-product v-norm v-dist
                 v-dist-squared planar-distance))

(defun v+ (a b)
  "The sum of the vectors A and B."
  (declare (type 3d-vector a b))
  (%make-3d-vector (+ (3d-vector-x a) (3d-vector-x b))
                   (+ (3d-vector-y a) (3d-vector-y b))
                   (+ (3d-vector-z a) (3d-vector-z b))))

(defun v- (a b)
  "The difference of the vectors A and B, A - B."
  (declare (type 3d-vector a b))
  (%make-3d-vector (- (3d-vector-x a) (3d-vector-x b))
                   (- (3d-vector-y a) (3d-vector-y b))
                   (- (3d-vector-z a) (3d-vector-z b))))

(defun v* (vector scalar)
  "VECTOR scaled by the real SCALAR."
  (declare (type 3d-vector vector) (type real scalar))
  (let ((scalar (float scalar 1d0)))
    (%make-3d-vector (* scalar (3d-vector-x vector))
                     (* scalar (3d-vector-y vector))
                     (* scalar (3d-vector-z vector)))))

(defun v*-pairwise (a b)
  "The vector of the products of the coordinates of A and B, coordinate by coordinate."
  (declare (type 3d-vector a b))
  (%make-3d-vector (* (3d-vector-x a) (3d-vector-x b))
                   (* (3d-vector-y a) (3d-vector-y b))
                   (* (3d-vector-z a) (3d-vector-z b))))

(defun v-inv (vector)
  "The negated VECTOR, -VECTOR."
  (declare (type 3d-vector vector))
  (%make-3d-vector (- (3d-vector-x vector)) (- (3d-vector-y vector))
                   (- (3d-vector-z vector))))

(defun dot-product (a b)
  "The dot product of the vectors A and B."
  (declare (type 3d-vector a b))
  (+ (* (3d-vector-x a) (3d-vector-x b))
     (* (3d-vector-y a) (3d-vector-y b))
     (* (3d-vector-z a) (3d-vector-z b))))

(defun cross-product (a b)
  "The cross product A x B of the vectors A and B."
  (declare (type 3d-vector a b))
  (let ((ax (3d-vector-x a)) (ay (3d-vector-y a)) (az (3d-vector-z a))
        (bx (3d-vector-x b)) (by (3d-vector-y b)) (bz (3d-vector-z b)))
    (%make-3d-vector (- (* ay bz) (* az by))
                     (- (* az bx) (* ax bz))
                     (- (* ax by) (* ay bx)))))

(defun v-norm (vector)
  "The Euclidean length of VECTOR."
  (declare (type 3d-vector vector))
  (let ((x (3d-vector-x vector)) (y (3d-vector-y vector)) (z (3d-vector-z vector)))
    (sqrt (the (double-float 0d0) (+ (* x x) (* y y) (* z z))))))

(defun v-dist-squared (a b)
  "The squared Euclidean distance between the points A and B."
  (declare (type 3d-vector a b))
  (let ((dx (- (3d-vector-x a) (3d-vector-x b)))
        (dy (- (3d-vector-y a) (3d-vector-y b)))
        (dz (- (3d-vector-z a) (3d-vector-z b))))
    (the (double-float 0d0) (+ (* dx dx) (* dy dy) (* dz dz)))))

(defun v-dist (a b)
  "The Euclidean distance between the points A and B."
  (declare (type 3d-vector a b))
  (sqrt (v-dist-squared a b)))

(defun planar-distance (a b)
  "The distance between the points A and B projected onto the XY plane, the
distance a mobile base travels between them."
  (declare (type 3d-vector a b))
  (let ((dx (- (3d-vector-x a) (3d-vector-x b)))
        (dy (- (3d-vector-y a) (3d-vector-y b))))
    (sqrt (the (double-float 0d0) (+ (* dx dx) (* dy dy))))))

(defun normalize-vector (vector)
  "VECTOR scaled to length 1.  The zero vector has no direction: a
`transforms-error'."
  (declare (type 3d-vector vector))
  (let ((norm (v-norm vector)))
    (when (zerop norm)
      (transforms-error "normalize-vector: the zero vector ~a has no direction." vector))
    (let ((scale (/ norm)))
      (%make-3d-vector (* scale (3d-vector-x vector)) (* scale (3d-vector-y vector))
                       (* scale (3d-vector-z vector))))))

(defun angle-between-vectors (a b)
  "The angle in radians, in [0, pi], between the non-zero vectors A and B."
  (declare (type 3d-vector a b))
  (when (or (zerop (v-norm a)) (zerop (v-norm b)))
    (transforms-error "angle-between-vectors: the zero vector has no direction (~a, ~a)."
                      a b))
  ;; atan of |a x b| and a . b stays accurate near 0 and pi, where acos does not.
  (atan (v-norm (cross-product a b)) (dot-product a b)))

(defun interpolate-vector (a b ratio)
  "The point RATIO of the way from A to B: A at 0, B at 1, linearly."
  (declare (type 3d-vector a b) (type real ratio))
  (let ((ratio (float ratio 1d0)))
    (%make-3d-vector (+ (3d-vector-x a) (* ratio (- (3d-vector-x b) (3d-vector-x a))))
                     (+ (3d-vector-y a) (* ratio (- (3d-vector-y b) (3d-vector-y a))))
                     (+ (3d-vector-z a) (* ratio (- (3d-vector-z b) (3d-vector-z a)))))))

(defun v= (a b &optional (tolerance 1d-9))
  "True when the vectors A and B differ by at most TOLERANCE in every coordinate."
  (declare (type 3d-vector a b) (type real tolerance))
  (let ((tolerance (float tolerance 1d0)))
    (and (<= (abs (- (3d-vector-x a) (3d-vector-x b))) tolerance)
         (<= (abs (- (3d-vector-y a) (3d-vector-y b))) tolerance)
         (<= (abs (- (3d-vector-z a) (3d-vector-z b))) tolerance))))
