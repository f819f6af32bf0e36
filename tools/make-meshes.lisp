;;;; make-meshes.lisp -- writes the object meshes of meshes/ (ASCII STL) from the shapes below.
;;;;
;;;; Run from the project directory:  sbcl --script tools/make-meshes.lisp
;;;; Each mesh is in its object's frame (urdf/objects/<type>.urdf): the centre of
;;;; its bounding box (the cup: of its cylinder), x forward, z up, metres.

(defpackage #:cram-xform.make-meshes
  (:use #:cl))

(in-package #:cram-xform.make-meshes)

(defvar *triangles* '()
  "The triangles of the mesh being made, each a list of three (x y z) points
in counter-clockwise order seen from outside.")

(defun point (x y z)
  "A point as a list of double floats."
  (list (float x 1d0) (float y 1d0) (float z 1d0)))

(defun triangle (a b c)
  "Add the triangle A B C."
  (push (list a b c) *triangles*))

(defun quad (a b c d)
  "Add the quadrilateral A B C D (counter-clockwise from outside) as two triangles."
  (triangle a b c)
  (triangle a c d))

(defun box (size-x size-y size-z &key (x 0) (y 0) (z 0))
  "Add a box of the given edge lengths centred at X Y Z."
  (let ((x0 (- x (/ size-x 2))) (x1 (+ x (/ size-x 2)))
        (y0 (- y (/ size-y 2))) (y1 (+ y (/ size-y 2)))
        (z0 (- z (/ size-z 2))) (z1 (+ z (/ size-z 2))))
    (flet ((p (x y z) (point x y z)))
      (quad (p x0 y0 z0) (p x0 y1 z0) (p x1 y1 z0) (p x1 y0 z0))
      (quad (p x0 y0 z1) (p x1 y0 z1) (p x1 y1 z1) (p x0 y1 z1))
      (quad (p x0 y0 z0) (p x1 y0 z0) (p x1 y0 z1) (p x0 y0 z1))
      (quad (p x0 y1 z0) (p x0 y1 z1) (p x1 y1 z1) (p x1 y1 z0))
      (quad (p x0 y0 z0) (p x0 y0 z1) (p x0 y1 z1) (p x0 y1 z0))
      (quad (p x1 y0 z0) (p x1 y1 z0) (p x1 y1 z1) (p x1 y0 z1)))))

(defun revolve (profile &key (segments 32) close-bottom)
  "Add the surface swept by PROFILE, a list of (radius z) pairs, about the z
axis; the profile runs so that its outside is on the right going up.  With
CLOSE-BOTTOM, the first point's circle is closed by a disc facing down."
  (loop for k below segments
        for a0 = (* 2 pi (/ k segments))
        for a1 = (* 2 pi (/ (1+ k) segments))
        do (loop for ((r0 z0) (r1 z1)) on profile
                 while r1
                 do (quad (point (* r0 (cos a0)) (* r0 (sin a0)) z0)
                          (point (* r0 (cos a1)) (* r0 (sin a1)) z0)
                          (point (* r1 (cos a1)) (* r1 (sin a1)) z1)
                          (point (* r1 (cos a0)) (* r1 (sin a0)) z1)))
           (when close-bottom
             (destructuring-bind (r z) (first profile)
               (triangle (point 0 0 z)
                         (point (* r (cos a1)) (* r (sin a1)) z)
                         (point (* r (cos a0)) (* r (sin a0)) z))))))

(defun cup ()
  "A cup 0.08 m across and 0.10 m high, open at the top, its handle towards +x."
  (revolve '((0.04 -0.05) (0.04 0.05) (0.036 0.05) (0.036 -0.044) (0 -0.044)) :close-bottom t)
  (box 0.012 0.012 0.06 :x 0.059)
  (box 0.02 0.012 0.01 :x 0.05 :z 0.025)
  (box 0.02 0.012 0.01 :x 0.05 :z -0.025))

(defun milk ()
  "A milk carton, 0.095 x 0.06 x 0.20 m, its gable along y."
  (box 0.095 0.06 0.18 :z -0.01)
  (let ((x0 -0.0475) (x1 0.0475) (y0 -0.03) (y1 0.03) (z0 0.08) (z1 0.1))
    (quad (point x0 y0 z0) (point x1 y0 z0) (point x1 0 z1) (point x0 0 z1))
    (quad (point x0 y1 z0) (point x0 0 z1) (point x1 0 z1) (point x1 y1 z0))
    (triangle (point x0 y0 z0) (point x0 0 z1) (point x0 y1 z0))
    (triangle (point x1 y0 z0) (point x1 y1 z0) (point x1 0 z1))))

(defun breakfast-cereal ()
  "A cereal box, 0.19 x 0.07 x 0.30 m."
  (box 0.19 0.07 0.3))

(defun spoon ()
  "A spoon 0.15 m long: a handle and a shallow bowl at +x."
  (box 0.1 0.012 0.004 :x -0.025 :z -0.003)
  (box 0.05 0.03 0.01 :x 0.05))

(defun bowl ()
  "A bowl 0.16 m across its rim and 0.06 m high, flaring from a 0.09 m base."
  (revolve '((0.045 -0.03) (0.065 0.0) (0.08 0.03) (0.075 0.03) (0.06 0.0) (0.04 -0.022)
             (0 -0.022))
           :close-bottom t))

(defun tray ()
  "A tray 0.45 x 0.30 m with a 0.01 m plate and a rim 0.03 m high."
  (box 0.45 0.3 0.01 :z -0.01)
  (box 0.45 0.01 0.03 :y 0.145)
  (box 0.45 0.01 0.03 :y -0.145)
  (box 0.01 0.28 0.03 :x 0.22)
  (box 0.01 0.28 0.03 :x -0.22))

(defun tray-base ()
  "The block a tray rests on, 0.33 x 0.22 x 0.05 m."
  (box 0.33 0.22 0.05))

(defun normal (triangle)
  "The unit normal of TRIANGLE by the right-hand rule."
  (destructuring-bind ((ax ay az) (bx by bz) (cx cy cz)) triangle
    (let* ((ux (- bx ax)) (uy (- by ay)) (uz (- bz az))
           (vx (- cx ax)) (vy (- cy ay)) (vz (- cz az))
           (nx (- (* uy vz) (* uz vy))) (ny (- (* uz vx) (* ux vz))) (nz (- (* ux vy) (* uy vx)))
           (length (sqrt (+ (* nx nx) (* ny ny) (* nz nz)))))
      (if (zerop length) (list 0d0 0d0 0d0) (list (/ nx length) (/ ny length) (/ nz length))))))

(defun write-stl (name pathname)
  "Write `*triangles*' as the ASCII STL solid NAME to PATHNAME."
  (with-open-file (out pathname :direction :output :if-exists :supersede)
    (format out "solid ~a~%" name)
    (dolist (triangle (reverse *triangles*))
      (format out "  facet normal ~{~,6f~^ ~}~%    outer loop~%" (normal triangle))
      (dolist (vertex triangle)
        (format out "      vertex ~{~,6f~^ ~}~%" vertex))
      (format out "    endloop~%  endfacet~%"))
    (format out "endsolid ~a~%" name)))

(defun make-meshes (directory)
  "Write every object's mesh into DIRECTORY."
  (ensure-directories-exist directory)
  (dolist (shape '(cup milk breakfast-cereal spoon bowl tray tray-base))
    (let ((*triangles* '())
          (name (string-downcase (symbol-name shape))))
      (funcall shape)
      (write-stl name (merge-pathnames (make-pathname :name name :type "stl") directory))
      (format t "~&~a: ~d triangles~%" name (length *triangles*)))))

(make-meshes (merge-pathnames "meshes/" (truename ".")))
