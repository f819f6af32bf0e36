;;;; Tests of src/world/poses.lisp: pose forms, pose arrays and composing poses.

(in-package #:cram-xform.world.tests)

(def-suite poses :in world
  :description "Poses between cl-tf and bullet-wrapper.")

(in-suite poses)

(defun random-pose ()
  "A pose at a random place turned by a random rotation."
  (cl-tf:make-pose (cl-tf:make-3d-vector (- (random 2d0) 1) (- (random 2d0) 1) (random 2d0))
                   (cl-tf:normalize (cl-tf:make-quaternion (- (random 2d0) 1) (- (random 2d0) 1)
                                                           (- (random 2d0) 1) (- (random 2d0) 1)))))

(test pose-forms-become-poses
  (is (cl-tf:pose= (cl-tf:make-identity-pose) (btr:ensure-pose nil)))
  (is (cl-tf:pose= (cl-tf:make-pose (cl-tf:make-3d-vector 1 2 3) (cl-tf:make-identity-rotation))
                   (btr:ensure-pose '((1 2 3) (0 0 0 1)))))
  (is (cl-tf:pose= (cl-tf:make-pose (cl-tf:make-3d-vector 1 2 3)
                                    (cl-tf:make-quaternion 0 0 (sqrt 0.5d0) (sqrt 0.5d0)))
                   (btr:ensure-pose '(1 2 3 0 0 1 1)))))

(test pose-arrays-hold-poses-exactly
  (let ((pose (random-pose)))
    (is (equalp pose (btr::array->pose (btr::pose->array pose))))))

(test composed-pose-arrays-equal-transformed-poses
  (let ((*random-state* (sb-ext:seed-random-state 7)))
    (dotimes (i 20)
      (let* ((parent (random-pose))
             (child (random-pose))
             (result (ffi-array 7)))
        (btr::compose-poses (btr::pose->array parent) 0 (btr::pose->array child) 0 result 0)
        (is (cl-tf:pose= (cl-tf:transform-pose (cl-tf:pose->transform parent) child)
                         (btr::array->pose result) 1d-12 1d-9))))))

(test relative-poses-invert-composition
  (let ((frame (random-pose))
        (pose (random-pose)))
    (is (cl-tf:pose= pose (btr::pose-in-frame frame (btr::relative-pose frame pose)) 1d-12 1d-9))))
