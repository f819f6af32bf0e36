;;;; Tests of src/world/shapes.lisp: shapes kept for reuse and missing mesh files.

(in-package #:cram-xform.world.tests)

(def-suite shapes :in world
  :description "The shapes worlds share.")

(in-suite shapes)

(defun write-box-stl (pathname size-x size-y size-z)
  "Write an ASCII STL of a box SIZE-X by SIZE-Y centred on the z axis, from z 0
up to SIZE-Z, to PATHNAME; returns PATHNAME."
  (let* ((x (/ size-x 2)) (y (/ size-y 2))
         (corners (vector (list (- x) (- y) 0) (list x (- y) 0) (list x y 0) (list (- x) y 0)
                          (list (- x) (- y) size-z) (list x (- y) size-z) (list x y size-z)
                          (list (- x) y size-z)))
         (faces '((0 2 1) (0 3 2) (4 5 6) (4 6 7) (0 1 5) (0 5 4)
                  (2 3 7) (2 7 6) (1 2 6) (1 6 5) (3 0 4) (3 4 7))))
    (with-open-file (stream pathname :direction :output :if-exists :supersede)
      (format stream "solid box~%")
      (dolist (face faces)
        (format stream " facet normal 0 0 0~%  outer loop~%")
        (dolist (corner face)
          (format stream "   vertex ~{~f ~}~%" (aref corners corner)))
        (format stream "  endloop~% endfacet~%"))
      (format stream "endsolid box~%"))
    pathname))

(test equal-primitives-share-one-shape
  (is (eq (btr::box-shape 0.1d0 0.2d0 0.3d0) (btr::box-shape 0.1d0 0.2d0 0.3d0)))
  (is (not (eq (btr::box-shape 0.1d0 0.2d0 0.3d0) (btr::box-shape 0.3d0 0.2d0 0.1d0))))
  (signals btr:world-error (btr::box-shape 0 1 1)))

(test a-mesh-is-loaded-once-per-scale
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((file (write-box-stl (merge-pathnames "box.stl" directory) 1 1 1)))
      (is (eq (btr::mesh-shape file :scale 0.5d0) (btr::mesh-shape file :scale 0.5d0)))
      (is (not (eq (btr::mesh-shape file :scale 0.5d0) (btr::mesh-shape file :scale 2)))))))

(test a-missing-mesh-names-its-path
  (let ((condition (handler-case (btr::mesh-shape "/nonexistent/meshes/cup.stl")
                     (btr:mesh-file-error (error) error))))
    (is (typep condition 'btr:mesh-file-error))
    (is (string= "/nonexistent/meshes/cup.stl" (btr:mesh-file-error-path condition)))))
