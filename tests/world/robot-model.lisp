;;;; Tests of src/world/robot-model.lisp: URDF objects whose links follow their joint states.

(in-package #:cram-xform.world.tests)

(def-suite robot-model :in world
  :description "Robots and environments from URDF.")

(in-suite robot-model)

(defparameter *test-arm-urdf*
  "<robot name=\"test_arm\">
  <link name=\"base\">
    <collision><geometry><box size=\"0.2 0.2 0.1\"/></geometry></collision>
  </link>
  <joint name=\"lift\" type=\"prismatic\">
    <parent link=\"base\"/><child link=\"column\"/>
    <origin xyz=\"0 0 0.05\"/><axis xyz=\"0 0 1\"/>
    <limit lower=\"0\" upper=\"0.3\" effort=\"10\" velocity=\"1\"/>
  </joint>
  <link name=\"column\">
    <collision><origin xyz=\"0 0 0.25\"/><geometry><cylinder radius=\"0.03\" length=\"0.5\"/></geometry></collision>
  </link>
  <joint name=\"shoulder\" type=\"revolute\">
    <parent link=\"column\"/><child link=\"arm\"/>
    <origin xyz=\"0 0 0.5\"/><axis xyz=\"0 0 1\"/>
    <limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"1\"/>
  </joint>
  <link name=\"arm\">
    <collision><origin xyz=\"0.2 0 0\"/><geometry><box size=\"0.4 0.04 0.04\"/></geometry></collision>
  </link>
  <joint name=\"wrist\" type=\"fixed\">
    <parent link=\"arm\"/><child link=\"hand\"/><origin xyz=\"0.43 0 0\"/>
  </joint>
  <link name=\"hand\">
    <collision><geometry><sphere radius=\"0.03\"/></geometry></collision>
    <collision><origin xyz=\"0 0 -0.04\"/><geometry><box size=\"0.02 0.02 0.02\"/></geometry></collision>
  </link>
  <joint name=\"finger\" type=\"revolute\">
    <parent link=\"hand\"/><child link=\"finger_link\"/>
    <origin xyz=\"0.03 0 0\"/><axis xyz=\"0 0 1\"/>
    <limit lower=\"-1.5\" upper=\"1.5\" effort=\"10\" velocity=\"1\"/>
    <mimic joint=\"shoulder\" multiplier=\"-1\" offset=\"0\"/>
  </joint>
  <link name=\"finger_link\">
    <collision><origin xyz=\"0.02 0 0\"/><geometry><box size=\"0.04 0.01 0.01\"/></geometry></collision>
  </link>
  <link name=\"marker\"/>
  <joint name=\"marker_joint\" type=\"fixed\">
    <parent link=\"base\"/><child link=\"marker\"/><origin xyz=\"0 0.1 0\"/>
  </joint>
</robot>"
  "A small arm: a lift, a shoulder turning about z, a hand of two collision
geometries and a finger mimicking the shoulder backwards.")

(defun test-arm-description ()
  "The description of the test arm."
  (cram-xform.ffi:load-urdf-from-string *test-arm-urdf* :name "test-arm.urdf"))

(defun add-test-arm (world &key (name :arm) (pose (at 1 0 0)))
  "Add the test arm named NAME to WORLD at POSE."
  (btr:add-object world :urdf name pose :urdf (test-arm-description)))

(defun origin-near-p (pose x y z &optional (tolerance 1d-6))
  "True when the origin of POSE is X Y Z within TOLERANCE."
  (let ((origin (cl-tf:origin pose)))
    (and (near-p x (cl-tf:x origin) tolerance) (near-p y (cl-tf:y origin) tolerance)
         (near-p z (cl-tf:z origin) tolerance))))

(test links-follow-the-joint-states
  (btr:with-new-world (world)
    (let ((arm (add-test-arm world)))
      (is (origin-near-p (btr:link-pose arm "hand") 1.43 0 0.55))
      (btr:set-robot-state-from-joints '(("lift" 0.2) ("shoulder" . 0.5)) arm)
      (let ((c (cos 0.5d0)) (s (sin 0.5d0)))
        (is (origin-near-p (btr:link-pose arm "arm") 1 0 0.75))
        (is (origin-near-p (btr:link-pose arm "hand") (+ 1 (* 0.43 c)) (* 0.43 s) 0.75))
        (is (origin-near-p (btr:link-pose arm "finger_link") (+ 1 (* 0.46 c)) (* 0.46 s) 0.75))
        ;; The finger turns back by as much as the shoulder turns.
        (is (cl-tf:pose= (at 0 0 0) (cl-tf:make-pose (cl-tf:make-3d-vector 0 0 0)
                                                     (cl-tf:orientation
                                                      (btr:link-pose arm "finger_link")))
                         1d-9 1d-9))
        (is (near-p -0.5 (btr:joint-state arm "finger") 1d-12))))))

(test the-bodies-of-the-links-move-with-them
  (btr:with-new-world (world)
    (let ((arm (add-test-arm world)))
      (is (= 6 (length (btr:object-bodies arm))))
      (setf (btr:joint-state arm "shoulder") (/ pi 2))
      ;; The arm's box now lies along y: a ray down through (1, 0.2) hits it.
      (let ((hit (cram-xform.ffi:ray-test (btr:physics-world world) '(1 0.2 2) '(1 0.2 0))))
        (is (eq arm (btr:body-owner world (cram-xform.ffi:ray-hit-body hit))))
        (is (near-p 0.57 (aref (cram-xform.ffi:ray-hit-position hit) 2) 1d-6))))))

(test joint-states-are-clamped-into-their-limits
  (btr:with-new-world (world)
    (let ((arm (add-test-arm world)))
      (setf (btr:joint-state arm "lift") 5)
      (is (near-p 0.3 (btr:joint-state arm "lift")))
      (setf (btr:joint-state arm "shoulder") -4)
      (is (near-p -2 (btr:joint-state arm "shoulder")))
      (is (equal '(0d0 0.3d0) (multiple-value-list (btr:joint-limits arm "lift"))))
      (is (equal '(("lift" . 0.3d0) ("shoulder" . -2d0)) (btr:joint-states arm))))))

(test moving-the-robot-moves-its-links
  (btr:with-new-world (world)
    (let ((arm (add-test-arm world)))
      (setf (btr:pose arm) (at 0 2 0 (/ pi 2)))
      (is (origin-near-p (btr:link-pose arm "hand") 0 2.43 0.55))
      (is (origin-near-p (btr:link-pose arm "marker") -0.1 2 0)))))

(test objects-attached-to-a-link-follow-it
  (btr:with-new-world (world)
    (let* ((arm (add-test-arm world))
           (cup (btr:add-object world :box :cup (at 1.43 0 0.6) :size '(0.05 0.05 0.05) :mass 0.1)))
      (btr:attach-object arm cup :link "hand")
      (is (equal "hand" (btr:object-attached arm cup)))
      (setf (btr:joint-state arm "shoulder") (/ pi 2))
      (is (origin-near-p (btr:pose cup) 1 0.43 0.6))
      (setf (btr:joint-state arm "lift") 0.1)
      (is (origin-near-p (btr:pose cup) 1 0.43 0.7)))))

(test unknown-links-and-joints-are-named
  (btr:with-new-world (world)
    (let ((arm (add-test-arm world)))
      (let ((condition (handler-case (btr:link-pose arm "elbow")
                         (btr:unknown-link-error (error) error))))
        (is (equal "elbow" (btr:unknown-link-error-link condition)))
        (is (eq :arm (btr:unknown-link-error-object condition))))
      (let ((condition (handler-case (btr:joint-state arm "elbow_joint")
                         (btr:unknown-joint-error (error) error))))
        (is (equal "elbow_joint" (btr:joint-error-joint condition))))
      (signals btr:unknown-joint-error (setf (btr:joint-state arm "elbow_joint") 1))
      (signals btr:joint-error (setf (btr:joint-state arm "finger") 1))
      (signals btr:joint-error (setf (btr:joint-state arm "wrist") 1)))))

(test links-and-joints-are-listed
  (btr:with-new-world (world)
    (let ((arm (add-test-arm world)))
      (is (equal "base" (first (btr:link-names arm))))
      (is (= 6 (length (btr:link-names arm))))
      (is (member "finger" (btr:joint-names arm) :test #'string=)))))
