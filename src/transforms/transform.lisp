;;;; Rigid transforms (a translation and a rotation): products, inverses, applying them.

(in-package #:cram-xform.transforms)

;; An inline constructor keeps the double floats unboxed on their way into the struct.
(declaim (inline %make-transform))

(defstruct (transform (:constructor %make-transform (translation rotation))
                      (:conc-name transform-)
                      (:copier nil))
  "A rigid transform: first the rotation, then the translation.  Immutable."
  (translation (make-identity-vector) :type 3d-vector :read-only t)
  (rotation (make-identity-rotation) :type quaternion :read-only t))

(defmethod print-object ((transform transform) stream)
  (print-transforms-object transform stream 'make-transform
                           (list (transform-translation transform)
                                 (transform-rotation transform))))

(defmethod make-load-form ((transform transform) &optional environment)
  (make-load-form-saving-slots transform :environment environment))

(setf (documentation 'transform-p 'function)
      "True when OBJECT is a transform (a transform-stamped is one too).")

(declaim (inline make-transform translation rotation %transform* transform-point))

(defun make-transform (translation rotation)
  "The transform that rotates by the quaternion ROTATION, then translates by the
3d-vector TRANSLATION."
  (declare (type 3d-vector translation) (type quaternion rotation))
  (%make-transform translation rotation))

(defun make-identity-transform ()
  "The transform that changes nothing."
  (%make-transform (make-identity-vector) (make-identity-rotation)))

(defgeneric copy-transform (transform &key translation rotation)
  (:documentation "A new transform equal to TRANSFORM except for the TRANSLATION
and ROTATION given; a stamped transform stays stamped, with its frames and stamp.")
  (:method ((transform transform) &key (translation (transform-translation transform))
                                       (rotation (transform-rotation transform)))
    (make-transform translation rotation)))

(defun translation (transform)
  "The translation of TRANSFORM, a 3d-vector."
  (transform-translation transform))

(defun rotation (transform)
  "The rotation of TRANSFORM, a quaternion."
  (transform-rotation transform))

(defun transform-point (transform point)
  "The 3d-vector POINT mapped by TRANSFORM: rotated, then translated."
  (declare (type transform transform) (type 3d-vector point))
  (let ((translation (transform-translation transform)))
    (multiple-value-bind (x y z)
        (rotated-coordinates (transform-rotation transform)
                             (3d-vector-x point) (3d-vector-y point) (3d-vector-z point))
      (%make-3d-vector (+ x (3d-vector-x translation)) (+ y (3d-vector-y translation))
                       (+ z (3d-vector-z translation))))))

(defun %transform* (a b)
  "The composition of the transforms A and B: B applied first, then A."
  (declare (type transform a b))
  (%make-transform (transform-point a (transform-translation b))
                   (%q* (transform-rotation a) (transform-rotation b))))

(defun transform* (transform &rest more-transforms)
  "The product of TRANSFORM and MORE-TRANSFORMS, left to right, as in CRAM:
(transform* map->base base->hand) is map->hand, so that (transform-point
(transform* a b) p) is (transform-point a (transform-point b p))."
  (declare (type transform transform))
  (let ((product transform))
    (dolist (next more-transforms product)
      (setf product (%transform* product next)))))

(define-compiler-macro transform* (&whole form transform &rest more-transforms)
  (if (null more-transforms)
      form
      (reduce (lambda (product next) `(%transform* ,product ,next))
              more-transforms :initial-value transform)))

(defun transform-inv (transform)
  "The inverse of TRANSFORM: (transform* a (transform-inv a)) is the identity."
  (declare (type transform transform))
  (let ((inverse-rotation (q-inv (transform-rotation transform))))
    (%make-transform (v-inv (rotate inverse-rotation (transform-translation transform)))
                     inverse-rotation)))

(defun transform= (a b &optional (distance-tolerance 1d-9) (angle-tolerance 1d-9))
  "True when the transforms A and B translate within DISTANCE-TOLERANCE (metres,
per coordinate) and rotate within ANGLE-TOLERANCE (radians) of each other."
  (declare (type transform a b))
  (and (v= (transform-translation a) (transform-translation b) distance-tolerance)
       (q= (transform-rotation a) (transform-rotation b) angle-tolerance)))

(defun transform->matrix (transform)
  "The 4x4 homogeneous matrix, a (simple-array double-float (4 4)), of TRANSFORM."
  (declare (type transform transform))
  (let ((rotation (quaternion->matrix (transform-rotation transform)))
        (translation (transform-translation transform))
        (matrix (make-array '(4 4) :element-type 'double-float :initial-element 0d0)))
    (dotimes (row 3)
      (dotimes (column 3)
        (setf (aref matrix row column) (aref rotation row column))))
    (setf (aref matrix 0 3) (3d-vector-x translation)
          (aref matrix 1 3) (3d-vector-y translation)
          (aref matrix 2 3) (3d-vector-z translation)
          (aref matrix 3 3) 1d0)
    matrix))

(defun matrix->transform (matrix)
  "The transform of the 4x4 homogeneous matrix MATRIX, a 2D array of reals."
  (declare (type (array * (* *)) matrix))
  (unless (and (>= (array-dimension matrix 0) 3) (>= (array-dimension matrix 1) 4))
    (transforms-error "matrix->transform: ~a is no homogeneous transform matrix." matrix))
  (make-transform (make-3d-vector (aref matrix 0 3) (aref matrix 1 3) (aref matrix 2 3))
                  (matrix->quaternion matrix)))

(defun transform->list (transform)
  "TRANSFORM as the list (x y z qx qy qz qw), the C API's layout."
  (declare (type transform transform))
  (let ((translation (transform-translation transform))
        (rotation (transform-rotation transform)))
    (list (3d-vector-x translation) (3d-vector-y translation) (3d-vector-z translation)
          (quaternion-x rotation) (quaternion-y rotation) (quaternion-z rotation)
          (quaternion-w rotation))))

(defun list->transform (list)
  "The transform of LIST, seven reals (x y z qx qy qz qw) as `transform->list' makes."
  (unless (and (alexandria:proper-list-p list) (= (length list) 7) (every #'realp list))
    (transforms-error "list->transform: ~s is not a list of seven reals (x y z qx qy qz qw)."
                      list))
  (destructuring-bind (x y z qx qy qz qw) list
    (%make-transform (make-3d-vector x y z) (make-quaternion qx qy qz qw))))
