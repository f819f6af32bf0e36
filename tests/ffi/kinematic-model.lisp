;;;; Tests of src/ffi/kinematic-model.lisp: forward kinematics, clamping, chains, Jacobians, IK.

(in-package #:cram-xform.ffi.tests)

(def-suite kinematic-model :in ffi
  :description "Kinematic models of URDFs through bullet-wrapper.")

(in-suite kinematic-model)

(defun arm-model ()
  "The kinematic model of the two-link arm fixture."
  (cram-xform.ffi:urdf-description-kinematic-model (two-link-arm)))

(defun link-pose (model poses name)
  "The pose of link NAME in POSES, a list of 7 numbers."
  (cram-xform.ffi:link-pose-list poses (cram-xform.ffi:kinematic-link-index model name)))

(defun yaw-quaternion (angle)
  "The quaternion (x y z w) of a rotation by ANGLE about z."
  (list 0 0 (sin (/ angle 2)) (cos (/ angle 2))))

(test variables-are-the-moving-joints-that-mimic-nothing
  (let ((model (arm-model)))
    (is (equalp #("shoulder_joint" "elbow_joint") (cram-xform.ffi:kinematic-model-variable-names model)))
    (is (null (cram-xform.ffi:kinematic-variable-index model "finger_joint" :errorp nil)))
    (signals cram-xform.ffi:bullet-wrapper-error
      (cram-xform.ffi:kinematic-variable-index model "finger_joint"))))

(test forward-kinematics-match-the-hand-computed-poses
  (let ((model (arm-model)))
    ;; Stretched out: the tool 0.5d0 + 0.3d0 m along x, 0.1d0 m up.
    (let ((poses (cram-xform.ffi:compute-link-poses model '(0 0))))
      (is (close-list-p '(0 0 0 0 0 0 1) (link-pose model poses "base_link")))
      (is (close-list-p '(0.8d0 0 0.1d0 0 0 0 1) (link-pose model poses "tool_frame"))))
    ;; Shoulder +90 degrees, elbow -90: the forearm starts at (0 0.5d0 0.1d0) and
    ;; points along x again; the finger mimics -0.5d0 * elbow + 0.1.
    (let ((poses (cram-xform.ffi:compute-link-poses model (list (/ pi 2) (- (/ pi 2))))))
      (is (close-list-p (append '(0 0 0.1d0) (yaw-quaternion (/ pi 2)))
                        (link-pose model poses "upper_link")))
      (is (close-list-p '(0 0.5d0 0.1d0 0 0 0 1) (link-pose model poses "fore_link")))
      (is (close-list-p '(0.3d0 0.5d0 0.1d0 0 0 0 1) (link-pose model poses "tool_frame")))
      (is (close-list-p (append '(0.2d0 0.5d0 0.1d0) (yaw-quaternion (+ (/ pi 4) 0.1d0)))
                        (link-pose model poses "finger_link"))))
    ;; Both at 45 degrees: the forearm at 0.5d0 (cos 45, sin 45), pointing along y.
    (let ((poses (cram-xform.ffi:compute-link-poses model (list (/ pi 4) (/ pi 4))))
          (c (* 0.5d0 (cos (/ pi 4)))))
      (is (close-list-p (append (list c (+ c 0.3d0) 0.1d0) (yaw-quaternion (/ pi 2)))
                        (link-pose model poses "tool_frame"))))))

(test mimic-joints-follow-their-master
  (let ((positions (cram-xform.ffi:all-joint-positions (arm-model) '(0.3d0 -1))))
    (is (close-list-p '(0.3d0 -1 0.6d0 0) (coerce positions 'list)))))

(test joint-limits-clamp
  (multiple-value-bind (clamped count)
      (cram-xform.ffi:clamp-joint-positions (arm-model) '(2 -3))
    (is (= 2 count))
    (is (close-list-p (list (/ pi 2) -2) (coerce clamped 'list))))
  (multiple-value-bind (clamped count)
      (cram-xform.ffi:clamp-joint-positions (arm-model) '(0.5d0 1))
    (is (= 0 count))
    (is (close-list-p '(0.5d0 1) (coerce clamped 'list)))))

(test bad-positions-are-refused
  (let ((model (arm-model)))
    (signals cram-xform.ffi:bullet-wrapper-error (cram-xform.ffi:compute-link-poses model '(0)))
    (signals cram-xform.ffi:bullet-wrapper-error
      (cram-xform.ffi:compute-link-poses
       model (list 0 sb-ext:double-float-positive-infinity)))))

(test batched-forward-kinematics-equal-single-calls
  (let* ((model (arm-model))
         (batch (cram-xform.ffi:compute-link-poses-batch model '(0 0 0.5d0 -0.5d0 1 1) 3)))
    (loop for (shoulder elbow) on '(0 0 0.5d0 -0.5d0 1 1) by #'cddr
          for offset from 0 by (* 7 5)
          do (is (close-list-p (coerce (cram-xform.ffi:compute-link-poses model (list shoulder elbow))
                                       'list)
                               (coerce (subseq batch offset (+ offset 35)) 'list))))))

(test the-chain-jacobian-matches-the-hand-computed-one
  (let* ((chain (cram-xform.ffi:kinematic-chain (arm-model) "base_link" "tool_frame"))
         (jacobian (cram-xform.ffi:chain-jacobian chain '(0 0))))
    (is (equal '("shoulder_joint" "elbow_joint") (cram-xform.ffi:kinematic-chain-variable-names chain)))
    ;; Columns: z x (tool - joint origin) and z, for both joints.
    (is (close-list-p '(0 0 0.8d0 0.3d0 0 0 0 0 0 0 1 1)
                      (loop for row below 6 append (list (aref jacobian row 0) (aref jacobian row 1)))))))

(test the-jacobian-predicts-small-motions
  (let* ((chain (cram-xform.ffi:kinematic-chain (arm-model) "upper_link" "tool_frame"))
         (q 0.4d0) (dq 1d-6)
         (before (cram-xform.ffi:chain-tip-pose chain (list q)))
         (after (cram-xform.ffi:chain-tip-pose chain (list (+ q dq))))
         (jacobian (cram-xform.ffi:chain-jacobian chain (list q))))
    (is (< (abs (- (/ (- (aref after 0) (aref before 0)) dq) (aref jacobian 0 0))) 1d-5))
    (is (< (abs (- (/ (- (aref after 1) (aref before 1)) dq) (aref jacobian 1 0))) 1d-5))))

(test a-chain-needs-its-base-above-its-tip
  (let ((model (arm-model)))
    (signals cram-xform.ffi:bullet-wrapper-error
      (cram-xform.ffi:kinematic-chain model "tool_frame" "base_link"))
    (signals cram-xform.ffi:bullet-wrapper-error
      (cram-xform.ffi:kinematic-chain model "base_link" "no_such_link"))
    (is (eq (cram-xform.ffi:kinematic-chain model "base_link" "tool_frame")
            (cram-xform.ffi:kinematic-chain model "base_link" "tool_frame")))))

(test ik-finds-a-reachable-goal
  (let* ((chain (cram-xform.ffi:kinematic-chain (arm-model) "base_link" "tool_frame"))
         (goal (cram-xform.ffi:chain-tip-pose chain '(0.3d0 0.7d0))))
    (multiple-value-bind (positions outcome info)
        (cram-xform.ffi:solve-chain-ik chain goal '(0 0) :random-seed 1)
      (is (eq :solved outcome))
      (is (< (getf info :position-error) 1d-5))
      (is (close-list-p '(0.3d0 0.7d0) (coerce positions 'list) 1d-4)))))

(test ik-reports-a-goal-out-of-reach
  (let ((chain (cram-xform.ffi:kinematic-chain (arm-model) "base_link" "tool_frame")))
    (multiple-value-bind (positions outcome info)
        (cram-xform.ffi:solve-chain-ik chain '(2 0 0.1d0 0 0 0 1) '(0 0) :random-seed 1)
      (is (eq :out-of-reach outcome))
      (is (= 0 (getf info :attempts)))
      (is (= 2 (length positions))))))

(test ik-stays-within-the-limits
  ;; Straight up along y needs a shoulder of 90 degrees and an elbow of 0; a
  ;; pose behind the base needs more shoulder than the limit allows.
  (let ((chain (cram-xform.ffi:kinematic-chain (arm-model) "base_link" "tool_frame")))
    (multiple-value-bind (positions outcome)
        (cram-xform.ffi:solve-chain-ik chain (append '(-0.8d0 0 0.1d0) (yaw-quaternion pi)) '(0 0)
                                       :random-seed 1 :attempts 5)
      (is (not (eq :solved outcome)))
      (is (member outcome '(:joint-limits :not-converged)))
      (is (<= (abs (aref positions 0)) (/ pi 2)))
      (is (<= (abs (aref positions 1)) 2)))))

(test destroyed-models-are-refused
  (let ((model (arm-model)))
    (cram-xform.ffi:destroy-kinematic-model model)
    (signals cram-xform.ffi:invalid-handle-error (cram-xform.ffi:compute-link-poses model '(0 0)))))

(test the-c-api-refuses-handles-of-the-wrong-kind
  (let* ((model (arm-model))
         (handle (cram-xform.ffi::kinematic-model-handle model)))
    (cffi:with-foreign-objects ((links :int32) (joints :int32) (missing :int32))
      ;; A kinematic model's handle is no URDF model's, and a made-up one is nobody's.
      (signals cram-xform.ffi:invalid-handle-error
        (cram-xform.ffi:check-status (cram-xform.ffi::%urdf-counts handle links joints missing)))
      (signals cram-xform.ffi:invalid-handle-error
        (cram-xform.ffi:check-status (cram-xform.ffi::%kinematic-counts 12345 links joints))))))
