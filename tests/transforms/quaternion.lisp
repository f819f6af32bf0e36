;;;; Tests of quaternions as rotations.

(in-package #:cram-xform.transforms.tests)

(in-suite transforms)

(defparameter *half-sqrt-2* (/ (sqrt 2d0) 2)
  "sin 45 degrees, cos 45 degrees.")

(test make-quaternion-coerces-and-keeps-the-components
  (is (quaternion-is 1 2 3 4 (cl-tf:make-quaternion 1 2 3 4) 0))
  (is (quaternion-is 0 0 0 1 (cl-tf:make-identity-rotation) 0))
  (is (quaternion-is 0 0 0 9 (cl-tf:copy-quaternion (cl-tf:make-identity-rotation) :w 9) 0)))

(test axis-angle->quaternion-by-hand
  ;; 90 degrees about z: (0 0 sin 45 cos 45); the axis need not be of length 1.
  (is (quaternion-is 0 0 *half-sqrt-2* *half-sqrt-2*
                     (cl-tf:axis-angle->quaternion (v 0 0 3) (/ pi 2))))
  (is (quaternion-is 1 0 0 0 (cl-tf:axis-angle->quaternion (v 1 0 0) pi) 1d-15))
  (signals cl-tf:transforms-error (cl-tf:axis-angle->quaternion (v 0 0 0) 1)))

(test quaternion->axis-angle-inverts-axis-angle->quaternion
  (multiple-value-bind (axis angle)
      (cl-tf:quaternion->axis-angle (cl-tf:axis-angle->quaternion (v 0 2 0) 0.7d0))
    (is (vector-is 0 1 0 axis))
    (is (close-p 0.7d0 angle)))
  (multiple-value-bind (axis angle)
      (cl-tf:quaternion->axis-angle (cl-tf:make-identity-rotation))
    (is (vector-is 1 0 0 axis 0))
    (is (= 0 angle)))
  ;; -q is the same rotation: still the angle in [0, pi].
  (multiple-value-bind (axis angle)
      (cl-tf:quaternion->axis-angle (cl-tf:make-quaternion 0 0 -0.6d0 -0.8d0))
    (is (vector-is 0 0 1 axis))
    (is (close-p (* 2 (atan 0.6d0 0.8d0)) angle))))

(test rotating-x-by-90-degrees-about-z-gives-y
  (is (vector-is 0 1 0 (cl-tf:rotate (about-z (/ pi 2)) (v 1 0 0)) 1d-15))
  (is (vector-is -1 0 0 (cl-tf:rotate (about-z (/ pi 2)) (v 0 1 0)) 1d-15))
  (is (vector-is 0 0 5 (cl-tf:rotate (about-z 1.234d0) (v 0 0 5)) 1d-15)))

(test rotate-ignores-the-length-of-the-quaternion
  (let ((scaled (cl-tf:make-quaternion 0 0 (* 3 *half-sqrt-2*) (* 3 *half-sqrt-2*))))
    (is (vector-is 0 1 0 (cl-tf:rotate scaled (v 1 0 0)) 1d-15))))

(test q*-composes-right-to-left
  ;; 90 degrees about x, then 90 degrees about z: x -> x -> y, y -> z -> z.
  (let ((both (cl-tf:q* (about-z (/ pi 2))
                        (cl-tf:axis-angle->quaternion (v 1 0 0) (/ pi 2)))))
    (is (vector-is 0 1 0 (cl-tf:rotate both (v 1 0 0)) 1d-15))
    (is (vector-is 0 0 1 (cl-tf:rotate both (v 0 1 0)) 1d-15)))
  (is (cl-tf:q= (about-z 0.6d0) (cl-tf:q* (about-z 0.1d0) (about-z 0.2d0) (about-z 0.3d0))))
  (let ((rest-list (list (about-z 0.1d0) (about-z 0.2d0))))
    (is (cl-tf:q= (about-z 0.6d0) (apply #'cl-tf:q* (about-z 0.3d0) rest-list)))))

(test a-quaternion-times-its-inverse-is-the-identity
  (let ((q (cl-tf:make-quaternion 1 -2 3 0.5d0)))
    (is (quaternion-is 0 0 0 1 (cl-tf:q* q (cl-tf:q-inv q)) 1d-15))
    (is (quaternion-is 0 0 0 1 (cl-tf:q* (cl-tf:q-inv q) q) 1d-15)))
  (signals cl-tf:transforms-error (cl-tf:q-inv (cl-tf:make-quaternion 0 0 0 0))))

(test normalize-and-norm
  (is (= 5d0 (cl-tf:q-norm (cl-tf:make-quaternion 0 3 0 4))))
  (is (quaternion-is 0 0.6d0 0 0.8d0 (cl-tf:normalize (cl-tf:make-quaternion 0 3 0 4))))
  (is (= 30d0 (cl-tf:q-dot (cl-tf:make-quaternion 1 2 3 4) (cl-tf:make-quaternion 1 2 3 4))))
  (signals cl-tf:transforms-error (cl-tf:normalize (cl-tf:make-quaternion 0 0 0 0))))

(test euler-angles-by-hand
  (is (cl-tf:q= (about-z 0.5d0) (cl-tf:euler->quaternion :az 0.5d0)))
  (is (cl-tf:q= (cl-tf:axis-angle->quaternion (v 1 0 0) 0.5d0) (cl-tf:euler->quaternion :ax 0.5d0)))
  (is (cl-tf:q= (cl-tf:axis-angle->quaternion (v 0 1 0) 0.5d0) (cl-tf:euler->quaternion :ay 0.5d0)))
  ;; Fixed axes: roll first, then pitch, then yaw.
  (is (cl-tf:q= (cl-tf:q* (about-z 0.3d0)
                          (cl-tf:axis-angle->quaternion (v 0 1 0) 0.2d0)
                          (cl-tf:axis-angle->quaternion (v 1 0 0) 0.1d0))
                (cl-tf:euler->quaternion :ax 0.1d0 :ay 0.2d0 :az 0.3d0)
                1d-12)))

(test euler-angles-round-trip
  (loop for (roll pitch yaw) in '((0.1d0 0.2d0 0.3d0) (-2.5d0 1.2d0 3.0d0)
                                  (3.1d0 -1.5d0 -0.2d0) (0d0 0d0 0d0))
        do (destructuring-bind (&key ax ay az)
               (cl-tf:quaternion->euler (cl-tf:euler->quaternion :ax roll :ay pitch :az yaw))
             (is (close-p roll ax 1d-9))
             (is (close-p pitch ay 1d-9))
             (is (close-p yaw az 1d-9))))
  (is (every (lambda (expected actual) (close-p expected actual 1d-12))
             '(0d0 0d0 1d0)
             (cl-tf:quaternion->euler (about-z 1) :just-values t))))

(test angle-between-quaternions-is-the-angle-of-the-difference
  (multiple-value-bind (angle axis)
      (cl-tf:angle-between-quaternions (about-z 0.2d0) (about-z 0.9d0))
    (is (close-p 0.7d0 angle))
    (is (vector-is 0 0 1 axis)))
  ;; The other way round the same angle; never more than pi.
  (is (close-p 0.7d0 (cl-tf:angle-between-quaternions (about-z 0.9d0) (about-z 0.2d0))))
  (is (close-p (- (* 2 pi) 4) (cl-tf:angle-between-quaternions (about-z -2) (about-z 2))))
  (is (close-p 0 (cl-tf:angle-between-quaternions (about-z 1)
                                                  (cl-tf:make-quaternion
                                                   0 0 (- (sin 0.5d0)) (- (cos 0.5d0)))))))

(test slerp-halfway-between-two-rotations-about-z
  (is (cl-tf:q= (about-z 0.5d0) (cl-tf:slerp (cl-tf:make-identity-rotation) (about-z 1) 0.5d0)
                1d-12))
  (is (cl-tf:q= (about-z 0.25d0) (cl-tf:slerp (cl-tf:make-identity-rotation) (about-z 1) 0.25d0)
                1d-12))
  (is (cl-tf:q= (about-z 1) (cl-tf:slerp (cl-tf:make-identity-rotation) (about-z 1) 1) 1d-12))
  (is (cl-tf:q= (cl-tf:make-identity-rotation)
                (cl-tf:slerp (cl-tf:make-identity-rotation) (about-z 1) 0) 1d-12)))

(test slerp-takes-the-shorter-way
  ;; From +170 to -170 degrees the short way passes through 180, not through 0.
  (let ((from (about-z (* 170 (/ pi 180))))
        (to (about-z (* -170 (/ pi 180)))))
    (is (cl-tf:q= (about-z pi) (cl-tf:slerp from to 0.5d0) 1d-12)))
  ;; The same rotation written as -q: halfway is still the rotation itself.
  (let ((q (about-z 0.4d0)))
    (is (cl-tf:q= q (cl-tf:slerp q (cl-tf:make-quaternion 0 0 (- (cl-tf:z q)) (- (cl-tf:w q)))
                                 0.5d0)
                  1d-12))))

(test slerp-between-nearly-equal-rotations-stays-normalized
  (let ((result (cl-tf:slerp (about-z 0.3d0) (about-z 0.300001d0) 0.5d0)))
    (is (close-p 1 (cl-tf:q-norm result)))
    (is (cl-tf:q= (about-z 0.3000005d0) result 1d-12))))

(test q=-treats-q-and-minus-q-as-the-same-rotation
  (is (cl-tf:q= (cl-tf:make-quaternion 0 0 0.6d0 0.8d0) (cl-tf:make-quaternion 0 0 -0.6d0 -0.8d0)))
  (is (not (cl-tf:q= (about-z 0.1d0) (about-z 0.2d0))))
  (is (cl-tf:q= (about-z 0.1d0) (about-z 0.2d0) 0.11d0)))

(test normalize-angle-wraps-into-minus-pi-to-pi
  (is (close-p 0.5d0 (cl-tf:normalize-angle (+ 0.5d0 (* 4 pi)))))
  (is (close-p (- (* 2 pi) 4) (cl-tf:normalize-angle -4)))
  (is (close-p pi (cl-tf:normalize-angle pi)))
  (is (close-p pi (cl-tf:normalize-angle (- pi)))))

(test rotation-matrices-by-hand-and-back
  (let ((matrix (cl-tf:quaternion->matrix (about-z (/ pi 2)))))
    (is (every (lambda (expected row-column)
                 (close-p expected (aref matrix (first row-column) (second row-column)) 1d-15))
               '(0 -1 0 1 0 0 0 0 1)
               (loop for row below 3 nconc (loop for column below 3 collect (list row column))))))
  (dolist (q (list (about-z 0.3d0) (about-z 3.1d0) (cl-tf:euler->quaternion :ax 3 :ay 0.1d0 :az -1)
                   (cl-tf:euler->quaternion :ax 0.2d0 :ay 3.1d0 :az 0.1d0)
                   (cl-tf:axis-angle->quaternion (v 1 1 1) 3.0d0)))
    (is (cl-tf:q= q (cl-tf:matrix->quaternion (cl-tf:quaternion->matrix q)) 1d-12)))
  (signals cl-tf:transforms-error (cl-tf:matrix->quaternion (make-array '(2 2)))))
