;;;; Tests of src/ffi/urdf-description.lisp: URDF files read into descriptions, and their failures.

(in-package #:cram-xform.ffi.tests)

(def-suite urdf-description :in ffi
  :description "Loading URDF files and strings into Lisp descriptions.")

(in-suite urdf-description)

(defun two-link-arm (&rest arguments)
  "The two-link arm fixture, loaded with ARGUMENTS, its finger mesh found through tests/fixtures/."
  (apply #'cram-xform.ffi:load-urdf (cram-xform.tests:fixture-file "two-link-arm.urdf")
         (append arguments
                 (list :search-path (list (cram-xform.tests:fixture-file ""))))))

(defun close-list-p (expected actual &optional (tolerance 1d-9))
  "True when the lists of numbers EXPECTED and ACTUAL agree within TOLERANCE."
  (and (= (length expected) (length actual))
       (every (lambda (e a) (< (abs (- e a)) tolerance)) expected actual)))

(test links-come-parents-first-and-joint-i-is-the-parent-of-link-i+1
  (let* ((arm (two-link-arm))
         (links (cram-xform.ffi:urdf-description-links arm))
         (joints (cram-xform.ffi:urdf-description-joints arm)))
    (is (equal '("base_link" "upper_link" "fore_link" "finger_link" "tool_frame")
               (map 'list #'cram-xform.ffi:urdf-link-name links)))
    (is (string= "two_link_arm" (cram-xform.ffi:urdf-description-name arm)))
    (loop for joint across joints
          for index from 0
          do (is (= (1+ index) (cram-xform.ffi:urdf-joint-child-link joint)))
             (is (< (cram-xform.ffi:urdf-joint-parent-link joint)
                    (cram-xform.ffi:urdf-joint-child-link joint))))
    (is (equal '(2 3) (sort (copy-list (cram-xform.ffi:urdf-link-child-joints (aref links 2))) #'<)))
    (is (null (cram-xform.ffi:urdf-link-parent-joint (aref links 0))))))

(test joints-carry-type-axis-origin-limits-and-mimic
  (let* ((arm (two-link-arm))
         (shoulder (cram-xform.ffi:find-urdf-joint arm "shoulder_joint"))
         (finger (cram-xform.ffi:find-urdf-joint arm "finger_joint"))
         (tool (cram-xform.ffi:find-urdf-joint arm "tool_joint")))
    (is (eq :revolute (cram-xform.ffi:urdf-joint-type shoulder)))
    (is (close-list-p '(0 0 1) (cram-xform.ffi:urdf-joint-axis shoulder)))
    (is (close-list-p '(0 0 0.1d0 0 0 0 1) (cram-xform.ffi:urdf-joint-origin shoulder)))
    (is (cram-xform.ffi:urdf-joint-limits-p shoulder))
    (is (close-list-p (list (- (/ pi 2)) (/ pi 2))
                      (list (cram-xform.ffi:urdf-joint-lower shoulder)
                            (cram-xform.ffi:urdf-joint-upper shoulder))))
    (is (= 1d0 (cram-xform.ffi:urdf-joint-velocity shoulder)))
    (is (eq :fixed (cram-xform.ffi:urdf-joint-type tool)))
    (is (= (cram-xform.ffi:urdf-joint-index (cram-xform.ffi:find-urdf-joint arm "elbow_joint"))
           (cram-xform.ffi:urdf-joint-mimic-joint finger)))
    (is (= -0.5d0 (cram-xform.ffi:urdf-joint-mimic-multiplier finger)))
    (is (= 0.1d0 (cram-xform.ffi:urdf-joint-mimic-offset finger)))))

(test links-carry-geometry-inertial-and-materials
  (let* ((arm (two-link-arm))
         (base (cram-xform.ffi:find-urdf-link arm "base_link"))
         (upper (cram-xform.ffi:find-urdf-link arm "upper_link"))
         (base-visual (first (cram-xform.ffi:urdf-link-visuals base)))
         (upper-visual (first (cram-xform.ffi:urdf-link-visuals upper))))
    (is (eq :box (cram-xform.ffi:urdf-geometry-type base-visual)))
    (is (close-list-p '(0.2d0 0.2d0 0.1d0) (cram-xform.ffi:urdf-geometry-size base-visual)))
    (is (string= "grey" (cram-xform.ffi:urdf-geometry-material base-visual)))
    (is (close-list-p '(0.5d0 0.5d0 0.5d0 1) (cram-xform.ffi:urdf-geometry-color base-visual)))
    (is (close-list-p '(0 0 0.05d0 0 0 0 1)
                      (cram-xform.ffi:urdf-geometry-origin
                       (first (cram-xform.ffi:urdf-link-collisions base)))))
    (is (eq :cylinder (cram-xform.ffi:urdf-geometry-type upper-visual)))
    (is (close-list-p '(0.03d0 0.5d0) (cram-xform.ffi:urdf-geometry-size upper-visual)))
    ;; rpy 0 pi/2 0 is the quaternion (0 sin(pi/4) 0 cos(pi/4)).
    (is (close-list-p (list 0.25d0 0 0 0 (sin (/ pi 4)) 0 (cos (/ pi 4)))
                      (cram-xform.ffi:urdf-geometry-origin upper-visual)))
    (is (string= "upper_visual" (cram-xform.ffi:urdf-geometry-name upper-visual)))
    (is (= 2d0 (cram-xform.ffi:urdf-link-mass upper)))
    (is (close-list-p '(0.001d0 0 0 0.0417d0 0 0.0417d0) (cram-xform.ffi:urdf-link-inertia upper)))
    (is (= 0d0 (cram-xform.ffi:urdf-link-mass base)))))

(test package-meshes-resolve-through-the-search-path
  (let* ((finger (first (cram-xform.ffi:urdf-link-visuals
                         (cram-xform.ffi:find-urdf-link (two-link-arm) "finger_link")))))
    (is (eq :mesh (cram-xform.ffi:urdf-geometry-type finger)))
    (is (cram-xform.ffi:urdf-geometry-mesh-found-p finger))
    (is (string= (namestring (cram-xform.tests:fixture-file "two_link_arm/meshes/finger.stl"))
                 (cram-xform.ffi:urdf-geometry-mesh-file finger)))
    (is (string= "package://two_link_arm/meshes/finger.stl"
                 (cram-xform.ffi:urdf-geometry-mesh-uri finger)))
    (is (close-list-p '(0.5d0 0.5d0 0.5d0) (cram-xform.ffi:urdf-geometry-mesh-scale finger)))))

(test relative-meshes-resolve-against-the-urdf-directory
  (let* ((xml "<robot name=\"r\"><link name=\"l\"><visual><geometry>
                 <mesh filename=\"meshes/finger.stl\"/></geometry></visual></link></robot>")
         (description (cram-xform.ffi:load-urdf-from-string
                       xml :base-directory (cram-xform.tests:fixture-file "two_link_arm/")))
         (mesh (first (cram-xform.ffi:urdf-link-visuals
                       (aref (cram-xform.ffi:urdf-description-links description) 0)))))
    (is (string= (namestring (cram-xform.tests:fixture-file "two_link_arm/meshes/finger.stl"))
                 (cram-xform.ffi:urdf-geometry-mesh-file mesh)))))

(test a-malformed-urdf-names-the-file-and-what-urdfdom-said
  (let ((file (cram-xform.tests:fixture-file "malformed.urdf")))
    (handler-case (progn (cram-xform.ffi:load-urdf file)
                         (fail "A malformed URDF loaded."))
      (cram-xform.ffi:urdf-parse-error (condition)
        (is (string= (namestring file) (cram-xform.ffi:urdf-error-file condition)))
        (is (search "no_such_link" (cram-xform.ffi:urdf-parse-error-parser-message condition)))
        (let ((report (princ-to-string condition)))
          (is (search (namestring file) report))
          (is (search "parent link [no_such_link] of joint [arm_joint] not found" report)))))))

(test broken-xml-gets-urdfdoms-message-too
  (handler-case (progn (cram-xform.ffi:load-urdf-from-string "<robot name=\"x\"><link"
                                                             :name "broken-string")
                       (fail "Broken XML loaded."))
    (cram-xform.ffi:urdf-parse-error (condition)
      (is (string= "broken-string" (cram-xform.ffi:urdf-error-file condition)))
      (is (plusp (length (cram-xform.ffi:urdf-parse-error-parser-message condition))))
      (is (not (search "gave no reason" (cram-xform.ffi:urdf-parse-error-parser-message
                                         condition)))))))

(test a-missing-file-is-a-urdf-error-naming-it
  (handler-case (progn (cram-xform.ffi:load-urdf "/nonexistent/robot.urdf")
                       (fail "A missing file loaded."))
    (cram-xform.ffi:urdf-error (condition)
      (is (eq :cxb-file-error (cram-xform.ffi:bullet-wrapper-error-status condition)))
      (is (search "/nonexistent/robot.urdf" (princ-to-string condition))))))

(test a-mimic-of-an-unknown-joint-is-refused
  (handler-case
      (progn
        (cram-xform.ffi:load-urdf-from-string
         "<robot name=\"m\"><link name=\"a\"/><link name=\"b\"/>
          <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>
           <limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>
           <mimic joint=\"ghost\"/></joint></robot>" :name "mimic-string")
        (fail "A mimic of an unknown joint loaded."))
    (cram-xform.ffi:urdf-error (condition)
      (is (search "ghost" (princ-to-string condition))))))

(test missing-meshes-are-all-listed
  (handler-case (progn (cram-xform.ffi:load-urdf (cram-xform.tests:fixture-file "two-link-arm.urdf"))
                       (fail "A URDF with a missing mesh loaded."))
    (cram-xform.ffi:urdf-missing-meshes-error (condition)
      (let ((missing (cram-xform.ffi:urdf-missing-meshes-error-missing-meshes condition)))
        (is (= 1 (length missing)))
        (is (string= "finger_link" (cram-xform.ffi:urdf-missing-mesh-link (first missing))))
        (is (search "package://two_link_arm/meshes/finger.stl" (princ-to-string condition)))))))

(test missing-meshes-are-replaced-on-request
  (let* ((arm (cram-xform.ffi:load-urdf (cram-xform.tests:fixture-file "two-link-arm.urdf")
                                        :missing-meshes :replace))
         (finger (first (cram-xform.ffi:urdf-link-visuals
                         (cram-xform.ffi:find-urdf-link arm "finger_link")))))
    (is (cram-xform.ffi:urdf-geometry-replaced-p finger))
    ;; finger_link has neither a collision nor an inertial: the fallback cube.
    (is (eq :box (cram-xform.ffi:urdf-geometry-type finger)))
    (is (close-list-p '(0.05d0 0.05d0 0.05d0) (cram-xform.ffi:urdf-geometry-size finger)))
    (is (= 1 (length (cram-xform.ffi:urdf-description-missing-meshes arm))))))

(test the-c-api-refuses-missing-meshes-listing-them
  (cffi:with-foreign-object (out-model :uint64)
    (handler-case
        (progn
          (cram-xform.ffi:check-status
           (cram-xform.ffi::%urdf-load-file
            (namestring (cram-xform.tests:fixture-file "two-link-arm.urdf")) "" 0 out-model))
          (fail "The C API loaded a URDF with a missing mesh."))
      (cram-xform.ffi:bullet-wrapper-error (condition)
        (is (eq :cxb-file-error (cram-xform.ffi:bullet-wrapper-error-status condition)))
        (is (search "finger.stl (link finger_link, visual)"
                    (cram-xform.ffi:bullet-wrapper-error-message condition)))))))

(test unknown-links-and-joints-are-named
  (let ((arm (two-link-arm)))
    (signals cram-xform.ffi:urdf-error (cram-xform.ffi:find-urdf-link arm "wing_link"))
    (signals cram-xform.ffi:urdf-error (cram-xform.ffi:find-urdf-joint arm "wing_joint"))))

;;; An expanded PR2 description whose package:// meshes are not here.

(defun expanded-pr2 (&rest arguments)
  "The expanded PR2 fixture, loaded with ARGUMENTS."
  (apply #'cram-xform.ffi:load-urdf
         (cram-xform.tests:fixture-file "pr2-expanded-missing-meshes.urdf") arguments))

(defun mesh-references (pathname)
  "How many mesh file names of the form package://... the file PATHNAME holds."
  (let ((text (uiop:read-file-string pathname))
        (reference "filename=\"package://"))
    (loop for start = (search reference text) then (search reference text :start2 (1+ start))
          while start count t)))

(test an-expanded-pr2-with-absent-meshes-fails-listing-every-one
  (handler-case (progn (expanded-pr2) (fail "The expanded PR2 loaded without its meshes."))
    (cram-xform.ffi:urdf-missing-meshes-error (condition)
      (let ((missing (cram-xform.ffi:urdf-missing-meshes-error-missing-meshes condition))
            (report (princ-to-string condition)))
        (is (= (mesh-references (cram-xform.tests:fixture-file "pr2-expanded-missing-meshes.urdf"))
               (length missing)))
        (is (search "package://pr2_description/meshes/upper_arm_v0/upper_arm.dae" report))
        (is (search "package://pr2_description/meshes/gripper_v0/l_finger_tip_L.stl" report))
        (is (find "r_upper_arm_link" missing :key #'cram-xform.ffi:urdf-missing-mesh-link
                                              :test #'string=))))))

(test an-expanded-pr2-loads-with-bounding-primitives-on-request
  (let* ((pr2 (expanded-pr2 :missing-meshes :replace))
         (geometries (loop for link across (cram-xform.ffi:urdf-description-links pr2)
                           append (cram-xform.ffi:urdf-link-visuals link)
                           append (cram-xform.ffi:urdf-link-collisions link))))
    (is (notany (lambda (geometry) (eq :mesh (cram-xform.ffi:urdf-geometry-type geometry)))
                geometries))
    (is (= (mesh-references (cram-xform.tests:fixture-file "pr2-expanded-missing-meshes.urdf"))
           (count-if #'cram-xform.ffi:urdf-geometry-replaced-p geometries)))
    ;; The base's visual mesh becomes its collision box.
    (let ((base-visual (first (cram-xform.ffi:urdf-link-visuals
                               (cram-xform.ffi:find-urdf-link pr2 "base_link")))))
      (is (eq :box (cram-xform.ffi:urdf-geometry-type base-visual)))
      (is (close-list-p '(0.668d0 0.668d0 0.3d0) (cram-xform.ffi:urdf-geometry-size base-visual)
                        1d-9)))
    ;; The upper arm has only its inertia: that of a uniform 0.3 x 0.12 x 0.12 m
    ;; box of 6.01769 kg about (0.21 0 -0.01), so the stand-in is that box there.
    (let* ((upper-arm (cram-xform.ffi:find-urdf-link pr2 "r_upper_arm_link"))
           (collision (first (cram-xform.ffi:urdf-link-collisions upper-arm))))
      (is (eq :box (cram-xform.ffi:urdf-geometry-type collision)))
      (is (close-list-p '(0.12d0 0.12d0 0.3d0)
                        (sort (copy-list (cram-xform.ffi:urdf-geometry-size collision)) #'<) 1d-4))
      (is (close-list-p '(0.21d0 0d0 -0.01d0)
                        (subseq (cram-xform.ffi:urdf-geometry-origin collision) 0 3) 1d-9))
      (is (string= "package://pr2_description/meshes/upper_arm_v0/upper_arm_L.stl"
                   (cram-xform.ffi:urdf-geometry-mesh-uri collision))))))
