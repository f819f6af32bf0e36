;;;; Tests of src/ffi/physics-bodies.lisp: poses, states, kinds, mass, velocities, activation and filters.

(in-package #:cram-xform.ffi.tests)

(def-suite physics-bodies :in ffi
  :description "Rigid bodies of physics worlds.")

(in-suite physics-bodies)

(defun make-falling-boxes (world count)
  "COUNT dynamic boxes stacked loosely above the ground of WORLD, as a body handle array."
  (let ((shape (ffi:make-box-shape 0.1d0 0.1d0 0.1d0)))
    (ffi:body-handle-array
     (loop for i below count
           collect (ffi:make-rigid-body world shape :kind :dynamic :mass 1
                                                    :pose (ffi:double-array (* 0.02d0 i) 0
                                                                            (+ 0.2d0 (* 0.15d0 i))
                                                                            0 0 0.1d0 1))))))

(test a-set-pose-reads-back
  (ffi:with-physics-world (world)
    (let ((body (ffi:make-rigid-body world (ffi:make-sphere-shape 0.1d0) :kind :kinematic)))
      (setf (ffi:body-pose body) (list 1 2 3 0 0 (sin 0.3d0) (cos 0.3d0)))
      (is (numbers-near-p (list 1 2 3 0 0 (sin 0.3d0) (cos 0.3d0)) (ffi:body-pose body) 1d-12)))))

(test batched-poses-equal-single-ones
  (ffi:with-physics-world (world)
    (let* ((bodies (make-falling-boxes world 3))
           (poses (ffi:bodies-poses bodies)))
      (is (numbers-near-p (ffi:body-pose (aref bodies 1)) (subseq poses 7 14) 0))
      (replace poses (ffi:double-array 5 5 5 0 0 0 1) :start1 7)
      (ffi:set-bodies-poses bodies poses)
      (is (numbers-near-p '(5 5 5 0 0 0 1) (ffi:body-pose (aref bodies 1)) 1d-12)))))

(test restored-states-are-bit-for-bit-and-simulate-the-same-after-a-reset
  (ffi:with-physics-world (world)
    (add-ground world)
    (let* ((bodies (make-falling-boxes world 4))
           (states (progn (ffi:step-physics-world world 0.01d0 20) (ffi:bodies-states bodies))))
      (flet ((run-from-states ()
               (ffi:set-bodies-states bodies states)
               (ffi:reset-physics-simulation world)
               (ffi:step-physics-world world 0.01d0 50)
               (ffi:bodies-poses bodies)))
        (ffi:step-physics-world world 0.01d0 5)
        (ffi:set-bodies-states bodies states)
        (is (equalp states (ffi:bodies-states bodies)))
        (let* ((start (ffi:bodies-poses bodies))
               (first-run (run-from-states)))
          (is (not (equalp start first-run)))
          (is (equalp first-run (run-from-states))))))))

(test kinematic-bodies-do-not-fall-until-made-dynamic
  (ffi:with-physics-world (world)
    (let ((body (ffi:make-rigid-body world (ffi:make-box-shape 0.1d0 0.1d0 0.1d0)
                                     :kind :dynamic :mass 2 :pose (pose-at 0 0 1))))
      (setf (ffi:body-kind body) :kinematic)
      (ffi:step-physics-world world 0.01d0 20)
      (is (eq :kinematic (ffi:body-kind body)))
      (is (= 1 (aref (ffi:body-pose body) 2)))
      (setf (ffi:body-kind body) :dynamic)
      (ffi:step-physics-world world 0.01d0 20)
      (is (< (aref (ffi:body-pose body) 2) 0.9d0))
      (is (= 2 (ffi:body-mass body))))))

(test dynamic-bodies-need-mass-and-a-convex-shape
  (ffi:with-physics-world (world)
    (signals ffi:bullet-wrapper-error
      (ffi:make-rigid-body world (ffi:make-sphere-shape 0.1d0) :kind :dynamic :mass 0))
    (signals ffi:bullet-wrapper-error
      (ffi:make-rigid-body world (ffi:make-plane-shape '(0 0 1) 0) :kind :dynamic :mass 1))
    (let ((body (ffi:make-rigid-body world (ffi:make-sphere-shape 0.1d0) :kind :dynamic :mass 1)))
      (signals ffi:bullet-wrapper-error (setf (ffi:body-mass body) 0))
      (setf (ffi:body-mass body) 3)
      (is (= 3 (ffi:body-mass body))))))

(test velocities-move-dynamic-bodies-only
  (ffi:with-physics-world (world)
    (setf (ffi:physics-world-gravity world) '(0 0 0))
    (let ((ball (ffi:make-rigid-body world (ffi:make-sphere-shape 0.1d0) :kind :dynamic :mass 1))
          (wall (ffi:make-rigid-body world (ffi:make-box-shape 1 1 1) :pose (pose-at 5 0 0))))
      (setf (ffi:body-velocity ball) '(1 0 0 0 0 0))
      (ffi:step-physics-world world 0.01d0 100)
      (is (numbers-near-p '(1 0 0) (subseq (ffi:body-pose ball) 0 3) 1d-6))
      (signals ffi:bullet-wrapper-error (setf (ffi:body-velocity wall) '(1 0 0 0 0 0))))))

(test activation-states-can-be-set
  (ffi:with-physics-world (world)
    (let ((body (ffi:make-rigid-body world (ffi:make-sphere-shape 0.1d0) :kind :dynamic :mass 1)))
      (is (eq :active (ffi:body-activation body)))
      (setf (ffi:body-activation body) :simulation-disabled)
      (ffi:step-physics-world world 0.01d0 10)
      (is (eq :simulation-disabled (ffi:body-activation body)))
      (is (= 0 (aref (ffi:body-pose body) 2))))))

(test bodies-whose-filters-exclude-each-other-pass-through
  (ffi:with-physics-world (world)
    (let* ((shape (ffi:make-box-shape 0.2d0 0.2d0 0.2d0))
           (floor-box (ffi:make-rigid-body world shape :pose (pose-at 0 0 0)))
           (ghost (ffi:make-rigid-body world shape :kind :dynamic :mass 1 :pose (pose-at 0 0 0.5d0)))
           (solid (ffi:make-rigid-body world shape :kind :dynamic :mass 1 :pose (pose-at 1 0 0.5d0)))
           (other-floor (ffi:make-rigid-body world shape :pose (pose-at 1 0 0))))
      (declare (ignore floor-box other-floor))
      (ffi:set-body-collision-filter ghost 4 4)
      (is (equal '(4 4) (multiple-value-list (ffi:body-collision-filter ghost))))
      (ffi:step-physics-world world 0.01d0 60)
      (is (< (aref (ffi:body-pose ghost) 2) 0))
      (is (< (abs (- 0.2d0 (aref (ffi:body-pose solid) 2))) 1d-2)))))

(test bodies-have-the-bounding-boxes-of-their-shapes
  (ffi:with-physics-world (world)
    (let ((body (ffi:make-rigid-body world (ffi:make-box-shape 0.2d0 0.4d0 0.6d0)
                                     :pose (pose-at 1 1 1))))
      (is (numbers-near-p '(0.9d0 0.8d0 0.7d0 1.1d0 1.2d0 1.3d0) (ffi:body-aabb body)))
      (is (numbers-near-p (ffi:body-aabb body)
                          (ffi:bodies-aabbs (ffi:body-handle-array (list body))) 0)))))

(test invalid-and-freed-body-handles-are-refused
  (ffi:with-physics-world (world)
    (let ((body (ffi:make-rigid-body world (ffi:make-sphere-shape 0.1d0)))
          (shape (ffi:make-sphere-shape 0.1d0)))
      (signals ffi:invalid-handle-error (ffi:body-pose 0))
      (signals ffi:invalid-handle-error (ffi:body-pose (ffi:collision-shape-handle shape)))
      (is (= (ffi:physics-world-handle world) (ffi:body-world-handle body)))
      (ffi:destroy-rigid-body body)
      (signals ffi:invalid-handle-error (ffi:body-pose body))
      (signals ffi:invalid-handle-error (ffi:destroy-rigid-body body))
      (signals ffi:invalid-handle-error
        (ffi:set-bodies-poses (ffi:body-handle-array (list body)) (pose-at 0 0 0))))))
