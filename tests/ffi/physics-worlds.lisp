;;;; Tests of src/ffi/physics-worlds.lisp: worlds, stepping, shapes and meshes loaded through assimp.

(in-package #:cram-xform.ffi.tests)

(def-suite physics-worlds :in ffi
  :description "Physics worlds, collision shapes and meshes.")

(in-suite physics-worlds)

(defun numbers-near-p (expected actual &optional (tolerance 1d-6))
  "True when the sequences of numbers EXPECTED and ACTUAL agree within TOLERANCE."
  (and (= (length expected) (length actual))
       (every (lambda (e a) (<= (abs (- e a)) tolerance)) expected actual)))

(defun pose-at (x y z)
  "The pose at X Y Z without rotation, as 7 doubles."
  (ffi:double-array x y z 0 0 0 1))

(defun add-ground (world)
  "Add the static plane z = 0 to WORLD; returns its body."
  (ffi:make-rigid-body world (ffi:make-plane-shape '(0 0 1) 0) :kind :static))

(defun write-text-file (pathname text)
  "Write TEXT to PATHNAME; returns PATHNAME."
  (with-open-file (stream pathname :direction :output :if-exists :supersede)
    (write-string text stream))
  pathname)

(defun write-cube-stl (pathname)
  "Write an ASCII STL of the unit cube from 0 0 0 to 1 1 1 to PATHNAME."
  (let ((corners #((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1)))
        (faces '((0 2 1) (0 3 2) (4 5 6) (4 6 7) (0 1 5) (0 5 4)
                 (2 3 7) (2 7 6) (1 2 6) (1 6 5) (3 0 4) (3 4 7))))
    (write-text-file
     pathname
     (with-output-to-string (stream)
       (format stream "solid cube~%")
       (dolist (face faces)
         (format stream " facet normal 0 0 0~%  outer loop~%")
         (dolist (corner face)
           (format stream "   vertex ~{~d ~}~%" (aref corners corner)))
         (format stream "  endloop~% endfacet~%"))
       (format stream "endsolid cube~%")))))

(test gravity-defaults-to-earths-and-can-be-changed
  (ffi:with-physics-world (world)
    (is (numbers-near-p '(0 0 -9.81d0) (ffi:physics-world-gravity world)))
    (setf (ffi:physics-world-gravity world) '(0 0 -1.62d0))
    (is (numbers-near-p '(0 0 -1.62d0) (ffi:physics-world-gravity world)))))

(test a-box-dropped-on-a-plane-comes-to-rest-at-its-half-height
  (ffi:with-physics-world (world)
    (add-ground world)
    (let ((box (ffi:make-rigid-body world (ffi:make-box-shape 0.2d0 0.2d0 0.1d0)
                                    :kind :dynamic :mass 1 :pose (pose-at 0 0 0.3d0))))
      (ffi:step-physics-world world 0.01d0 200)
      (let ((pose (ffi:body-pose box)))
        (is (< (abs (- (aref pose 2) 0.05d0)) 1d-3))
        (is (numbers-near-p '(0 0 0) (subseq (ffi:body-velocity box) 0 3) 1d-3))))))

(test stepping-needs-a-positive-time-step
  (ffi:with-physics-world (world)
    (let ((condition (handler-case (ffi:step-physics-world world 0 1)
                       (ffi:bullet-wrapper-error (error) error))))
      (is (typep condition 'ffi:bullet-wrapper-error))
      (is (eq :cxb-invalid-argument (ffi:bullet-wrapper-error-status condition))))))

(test bodies-are-listed-in-creation-order
  (ffi:with-physics-world (world)
    (let* ((shape (ffi:make-sphere-shape 0.1d0))
           (bodies (loop for i below 5
                         collect (ffi:make-rigid-body world shape :kind :dynamic :mass 1
                                                                  :pose (pose-at i 0 1)))))
      (ffi:destroy-rigid-body (second bodies))
      (is (equal (remove (second bodies) bodies) (ffi:physics-world-bodies world)))
      (ffi:reset-physics-simulation world)
      (is (equal (remove (second bodies) bodies) (ffi:physics-world-bodies world))))))

(test shapes-have-the-bounding-boxes-of-their-sizes
  (let ((identity (pose-at 0 0 0)))
    (is (numbers-near-p '(-0.1d0 -0.2d0 -0.3d0 0.1d0 0.2d0 0.3d0)
                        (ffi:shape-aabb (ffi:make-box-shape 0.2d0 0.4d0 0.6d0) identity)))
    (is (numbers-near-p '(-0.1d0 -0.1d0 -0.25d0 0.1d0 0.1d0 0.25d0)
                        (ffi:shape-aabb (ffi:make-cylinder-shape 0.1d0 0.5d0) identity)))
    (is (numbers-near-p '(-0.1d0 -0.1d0 -0.35d0 0.1d0 0.1d0 0.35d0)
                        (ffi:shape-aabb (ffi:make-capsule-shape 0.1d0 0.5d0) identity)))
    (is (numbers-near-p '(0.9d0 1.9d0 2.9d0 1.1d0 2.1d0 3.1d0)
                        (ffi:shape-aabb (ffi:make-sphere-shape 0.1d0) (pose-at 1 2 3))))
    (is (numbers-near-p '(0 0 0 1 2 1)
                        (ffi:shape-aabb (ffi:make-convex-hull-shape '(0 0 0 1 0 0 0 2 0 0 0 1))
                                        identity)
                        3d-3))))

(test compounds-cover-their-children-and-refuse-planes
  (let* ((box (ffi:make-box-shape 0.2d0 0.2d0 0.2d0))
         (compound (ffi:make-compound-shape (list (list box (pose-at 1 0 0))
                                                  (list box (pose-at -1 0 0))))))
    (is (numbers-near-p '(-1.1d0 -0.1d0 -0.1d0 1.1d0 0.1d0 0.1d0)
                        (ffi:shape-aabb compound (pose-at 0 0 0))))
    (signals ffi:bullet-wrapper-error
      (ffi:compound-shape-add compound (ffi:make-plane-shape '(0 0 1) 0) (pose-at 0 0 0)))))

(test meshes-load-with-their-scale
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((file (write-cube-stl (merge-pathnames "cube.stl" directory)))
           (mesh (ffi:load-triangle-mesh file :scale '(2 1 0.5d0))))
      (multiple-value-bind (vertices triangles) (ffi:triangle-mesh-counts mesh)
        (is (= 8 vertices))
        (is (= 12 triangles)))
      (is (numbers-near-p '(0 0 0 2 1 0.5d0) (ffi:triangle-mesh-aabb mesh)))
      (is (numbers-near-p '(0 0 0 2 1 0.5d0)
                          (ffi:shape-aabb (ffi:make-mesh-hull-shape mesh) (pose-at 0 0 0))
                          3d-3))
      (is (numbers-near-p '(1 0 0 3 1 0.5d0)
                          (ffi:shape-aabb (ffi:make-triangle-mesh-shape mesh) (pose-at 1 0 0))
                          1d-6)))))

(test obj-meshes-load-too
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((file (write-text-file (merge-pathnames "triangle.obj" directory)
                                  (format nil "v 0 0 0~%v 1 0 0~%v 0 1 0~%v 0 0 1~%~
                                               f 1 3 2~%f 1 2 4~%f 1 4 3~%f 2 3 4~%")))
           (mesh (ffi:load-triangle-mesh file)))
      (is (= 4 (nth-value 1 (ffi:triangle-mesh-counts mesh))))
      (is (numbers-near-p '(0 0 0 1 1 1) (ffi:triangle-mesh-aabb mesh))))))

(defparameter *tetrahedron-dae*
  "<?xml version=\"1.0\" encoding=\"utf-8\"?>
<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">
  <asset><unit name=\"meter\" meter=\"1\"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id=\"tetra\" name=\"tetra\">
      <mesh>
        <source id=\"tetra-positions\">
          <float_array id=\"tetra-positions-array\" count=\"12\">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
          <technique_common>
            <accessor source=\"#tetra-positions-array\" count=\"4\" stride=\"3\">
              <param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>
              <param name=\"Z\" type=\"float\"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id=\"tetra-vertices\"><input semantic=\"POSITION\" source=\"#tetra-positions\"/></vertices>
        <triangles count=\"4\">
          <input semantic=\"VERTEX\" source=\"#tetra-vertices\" offset=\"0\"/>
          <p>0 2 1 0 1 3 0 3 2 1 2 3</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id=\"scene\">
      <node id=\"tetra-node\"><translate>1 0 0</translate><instance_geometry url=\"#tetra\"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url=\"#scene\"/></scene>
</COLLADA>"
  "A COLLADA file of a tetrahedron with its corner at 1 0 0, z up.")

(test dae-meshes-load-in-their-own-frame-with-node-transforms
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((file (write-text-file (merge-pathnames "tetrahedron.dae" directory) *tetrahedron-dae*))
           (mesh (ffi:load-triangle-mesh file :scale 2)))
      (is (= 4 (nth-value 1 (ffi:triangle-mesh-counts mesh))))
      (is (numbers-near-p '(2 0 0 4 2 2) (ffi:triangle-mesh-aabb mesh))))))

(test a-missing-mesh-file-is-named
  (let* ((path "/nonexistent/cram-xform/cup.stl")
         (condition (handler-case (ffi:load-triangle-mesh path)
                      (ffi:mesh-file-error (error) error))))
    (is (typep condition 'ffi:mesh-file-error))
    (is (string= path (ffi:mesh-file-error-path condition)))
    (is (search path (princ-to-string condition)))))

(test an-unreadable-mesh-file-is-named
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((file (write-text-file (merge-pathnames "broken.stl" directory) "this is no mesh"))
           (condition (handler-case (ffi:load-triangle-mesh file)
                        (ffi:mesh-file-error (error) error))))
      (is (typep condition 'ffi:mesh-file-error))
      (is (search "broken.stl" (princ-to-string condition))))))
