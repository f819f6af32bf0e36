;;;; Collision shapes kept for reuse by every world: primitives by size, meshes by file and scale.

(in-package #:cram-xform.world)

;;; Shapes belong to no world, so a scenario set up a thousand times loads
;;; each mesh once.

(defvar *shapes* (make-hash-table :test #'equal)
  "The shapes made so far, by a key saying what they are.")

(defvar *shapes-lock* (bt:make-recursive-lock "btr shapes")
  "Serialises the making of shapes, which worlds of several threads share.")

(defun cached-shape (key make)
  "The shape for KEY, made by calling MAKE the first time."
  (bt:with-recursive-lock-held (*shapes-lock*)
    (or (gethash key *shapes*)
        (setf (gethash key *shapes*) (funcall make)))))

(defun clear-shapes ()
  "Forget every kept shape (bodies that use them keep theirs)."
  (bt:with-recursive-lock-held (*shapes-lock*)
    (maphash (lambda (key shape)
               (declare (ignore key))
               (ffi:destroy-shape shape))
             *shapes*)
    (clrhash *shapes*)))

(defun positive-size (name value)
  "VALUE as a double when it is a positive real; a `world-error' naming NAME otherwise."
  (unless (and (realp value) (plusp value))
    (world-error "The ~a ~s is not a positive size." name value))
  (float value 1d0))

(defun box-shape (size-x size-y size-z)
  "The box shape of edge lengths SIZE-X SIZE-Y SIZE-Z."
  (let ((size (list (positive-size "box size" size-x) (positive-size "box size" size-y)
                    (positive-size "box size" size-z))))
    (cached-shape (cons :box size) (lambda () (apply #'ffi:make-box-shape size)))))

(defun sphere-shape (radius)
  "The sphere shape of RADIUS."
  (let ((radius (positive-size "sphere radius" radius)))
    (cached-shape (list :sphere radius) (lambda () (ffi:make-sphere-shape radius)))))

(defun cylinder-shape (radius height)
  "The shape of a cylinder of RADIUS and HEIGHT along its z axis."
  (let ((radius (positive-size "cylinder radius" radius))
        (height (positive-size "cylinder height" height)))
    (cached-shape (list :cylinder radius height)
                  (lambda () (ffi:make-cylinder-shape radius height)))))

(defun plane-shape (normal constant)
  "The shape of the plane of points p with NORMAL . p = CONSTANT."
  (let ((normal (mapcar (lambda (value) (float value 1d0)) (coerce normal 'list)))
        (constant (float constant 1d0)))
    (cached-shape (list :plane normal constant) (lambda () (ffi:make-plane-shape normal constant)))))

(defun scale-list (scale)
  "SCALE (a real or three reals) as a list of three doubles."
  (if (realp scale)
      (make-list 3 :initial-element (float scale 1d0))
      (mapcar (lambda (factor) (float factor 1d0)) (coerce scale 'list))))

(defun mesh-shape (path &key (scale 1) (kind :convex-hull))
  "The shape of the mesh file PATH scaled by SCALE (a real or three): its
convex hull (KIND :convex-hull, for any body) or its triangles (KIND
:triangle-mesh, for static bodies).  A missing file signals a
`mesh-file-error' naming PATH."
  (let* ((file (namestring (merge-pathnames path)))
         (scale (scale-list scale))
         (key (list :mesh file scale kind)))
    (cached-shape key
                  (lambda ()
                    (let ((mesh (ffi:load-triangle-mesh file :scale scale)))
                      (unwind-protect
                           (ecase kind
                             (:convex-hull (ffi:make-mesh-hull-shape mesh))
                             (:triangle-mesh (ffi:make-triangle-mesh-shape mesh)))
                        (ffi:destroy-triangle-mesh mesh)))))))
