;;;; Tests of src/robot/object-types.lisp: the object models, their sizes and masses.

(in-package #:cram-xform.robot.tests)

(def-suite object-types :in robot :description "The object types' models.")

(in-suite object-types)

(defun vector-numbers (vector)
  "The 3d-vector VECTOR as a list x y z."
  (list (cl-tf:x vector) (cl-tf:y vector) (cl-tf:z vector)))

(test every-object-type-has-a-model-with-mass
  (dolist (type cram-xform.robot:*object-types*)
    (is (probe-file (cram-xform.robot:object-type-urdf-pathname type)))
    (is (plusp (cram-xform.robot:object-type-mass type)) "~s has no mass" type)
    (is (every (lambda (geometry) (cram-xform.ffi:urdf-geometry-mesh-found-p geometry))
               (cram-xform.ffi:urdf-link-visuals
                (aref (cram-xform.ffi:urdf-description-links
                       (cram-xform.robot:object-type-description type))
                      0))))))

(test object-types-have-their-real-sizes
  (loop for (type . size) in '((:milk 0.095d0 0.06d0 0.2d0)
                               (:breakfast-cereal 0.19d0 0.07d0 0.3d0)
                               (:spoon 0.15d0 0.03d0 0.01d0)
                               (:tray 0.45d0 0.3d0 0.03d0)
                               (:tray-base 0.33d0 0.22d0 0.05d0))
        do (is (close-to-p size (vector-numbers (cram-xform.robot:object-type-dimensions type)) 1d-9)
               "~s is not ~a" type size))
  ;; The cup: 0.08 across, 0.10 high, the handle adding 0.025 at +x.
  (is (close-to-p '(0.105d0 0.08d0 0.1d0)
                  (vector-numbers (cram-xform.robot:object-type-dimensions :cup)) 1d-9))
  (is (close-to-p '(-0.04d0 -0.04d0 -0.05d0)
                  (cram-xform.robot:object-type-bounds :cup) 1d-9)))

(test standing-poses-put-the-bottom-on-the-surface
  (let ((pose (cram-xform.robot:standing-pose :breakfast-cereal 0.85d0 1.4d0 0.6d0 :yaw (/ pi 2))))
    (is (close-to-p '(1.4d0 0.6d0 1.0d0) (vector-numbers (cl-tf:origin pose)) 1d-9))
    (is (< (abs (- (/ pi 2) (cl-tf:angle-between-quaternions (cl-tf:orientation pose)
                                                             (cl-tf:make-identity-rotation))))
           1d-9))))

(test a-tray-s-surface-is-its-plate-inside-and-its-rim-at-the-edge
  (is (= -0.005d0 (cram-xform.robot:object-type-surface-height :tray 0.1d0 0.05d0)) "the plate's top")
  (is (= 0.015d0 (cram-xform.robot:object-type-surface-height :tray 0.1d0 0.145d0)) "the rim's top")
  (is (null (cram-xform.robot:object-type-surface-height :tray 0.3d0 0d0)) "beside the tray")
  (is (= 0.005d0 (cram-xform.robot:object-type-surface-height :spoon 0d0 0d0))))

(test unknown-object-types-are-named
  (signals error (cram-xform.robot:object-type-urdf-pathname :teapot)))
