;;;; Physics worlds, collision shapes and meshes as Lisp objects over bullet-wrapper.

(in-package #:cram-xform.ffi)

;;; Geometry crosses the boundary as (simple-array double-float (*)) vectors:
;;; poses are 7 doubles x y z qx qy qz qw, points and vectors 3 doubles.

(deftype double-array (&optional (length '*))
  "A simple vector of double floats, as bullet-wrapper reads and writes them."
  `(simple-array double-float (,length)))

(declaim (inline make-double-array))
(defun make-double-array (length)
  "A new double array of LENGTH zeros."
  (make-array length :element-type 'double-float :initial-element 0d0))

(defun double-array (&rest values)
  "A double array of VALUES (reals)."
  (map 'double-array (lambda (value) (float value 1d0)) values))

(defun to-double-array (sequence)
  "SEQUENCE of reals as a double array (itself when it already is one)."
  (if (typep sequence 'double-array)
      sequence
      (map 'double-array (lambda (value) (float value 1d0)) sequence)))

(defmacro with-double-pointers (bindings &body body)
  "Bind each (POINTER ARRAY) of BINDINGS to the address of the double array
ARRAY, pinned while BODY runs."
  (if (null bindings)
      `(progn ,@body)
      (destructuring-bind ((pointer array) &rest more) bindings
        `(cffi:with-pointer-to-vector-data (,pointer ,array)
           (with-double-pointers ,more ,@body)))))

;;; Worlds

(defstruct (physics-world (:include foreign-resource)
                          (:constructor %make-physics-world (handle)))
  "A Bullet dynamics world held by bullet-wrapper; it owns its bodies.")

(setf (documentation 'physics-world-p 'function) "True for a `physics-world'."
      (documentation 'physics-world-handle 'function)
      "The world's bullet-wrapper handle, 0 once destroyed.")

(defun make-physics-world ()
  "A new physics world with gravity 0 0 -9.81, freed by `destroy-physics-world'
or, failing that, when it becomes garbage."
  (own-foreign-resource
   (%make-physics-world (with-out-handle (out) (check-status (%world-create out))))
   #'%world-destroy))

(defun destroy-physics-world (world)
  "Free the physics world WORLD and all its bodies now (a second call does nothing)."
  (release-foreign-resource world #'%world-destroy '%world-destroy))

(defmacro with-physics-world ((variable) &body body)
  "Run BODY with VARIABLE bound to a new physics world, destroyed when BODY exits."
  `(let ((,variable (make-physics-world)))
     (unwind-protect (progn ,@body)
       (destroy-physics-world ,variable))))

(defun physics-world-gravity (world)
  "The gravity of WORLD, a double array x y z."
  (let ((gravity (make-double-array 3)))
    (with-double-pointers ((pointer gravity))
      (check-status (%world-get-gravity (physics-world-handle world) pointer)))
    gravity))

(defun (setf physics-world-gravity) (gravity world)
  "Set the gravity of WORLD to GRAVITY, three reals."
  (let ((values (to-double-array gravity)))
    (with-double-pointers ((pointer values))
      (check-status (%world-set-gravity (physics-world-handle world) pointer))))
  gravity)

(defun step-physics-world (world time-step &optional (steps 1))
  "Simulate STEPS steps of TIME-STEP seconds each in WORLD."
  (check-status (%world-step (physics-world-handle world) (float time-step 1d0) steps)))

(defun physics-world-bodies (world)
  "The handles of WORLD's bodies, in creation order, as a list."
  (let ((handle (physics-world-handle world)))
    (cffi:with-foreign-object (count :int32)
      (check-status (%world-bodies handle 0 (cffi:null-pointer) count))
      (let ((capacity (cffi:mem-ref count :int32)))
        (cffi:with-foreign-object (bodies :uint64 (max capacity 1))
          (check-status (%world-bodies handle capacity bodies count))
          (loop for i below (min capacity (cffi:mem-ref count :int32))
                collect (cffi:mem-aref bodies :uint64 i)))))))

(defun reset-physics-simulation (world)
  "Make WORLD forget what its simulation remembers between steps, so that it
simulates from its bodies' states alone."
  (check-status (%world-reset-simulation (physics-world-handle world))))

;;; Shapes

(defstruct (collision-shape (:include foreign-resource)
                            (:constructor %make-collision-shape (handle kind)))
  "A collision shape held by bullet-wrapper; bodies of any world may share it."
  (kind :box :type keyword))

(setf (documentation 'collision-shape-kind 'function)
      "What the shape is: :box :sphere :cylinder :capsule :plane :convex-hull
:compound :triangle-mesh or :mesh-hull.")

(setf (documentation 'collision-shape-p 'function) "True for a `collision-shape'."
      (documentation 'collision-shape-handle 'function)
      "The shape's bullet-wrapper handle, 0 once destroyed.")

(defun own-shape (handle kind)
  "A `collision-shape' owning HANDLE."
  (own-foreign-resource (%make-collision-shape handle kind) #'%shape-destroy))

(defun destroy-shape (shape)
  "Drop the handle of SHAPE now; bodies made with it keep it."
  (release-foreign-resource shape #'%shape-destroy '%shape-destroy))

(defun make-box-shape (size-x size-y size-z)
  "A box of edge lengths SIZE-X SIZE-Y SIZE-Z centred on its origin."
  (let ((half (double-array (/ size-x 2) (/ size-y 2) (/ size-z 2))))
    (with-double-pointers ((pointer half))
      (own-shape (with-out-handle (out) (check-status (%shape-create-box pointer out))) :box))))

(defun make-sphere-shape (radius)
  "A sphere of RADIUS."
  (own-shape (with-out-handle (out) (check-status (%shape-create-sphere (float radius 1d0) out)))
             :sphere))

(defun make-cylinder-shape (radius length)
  "A cylinder of RADIUS and LENGTH along its z axis, centred on its origin."
  (own-shape (with-out-handle (out)
               (check-status (%shape-create-cylinder (float radius 1d0) (float length 1d0) out)))
             :cylinder))

(defun make-capsule-shape (radius length)
  "A capsule: a cylinder of RADIUS and LENGTH along z with half spheres on its ends."
  (own-shape (with-out-handle (out)
               (check-status (%shape-create-capsule (float radius 1d0) (float length 1d0) out)))
             :capsule))

(defun make-plane-shape (normal constant)
  "The plane of points p with NORMAL . p = CONSTANT (for static bodies)."
  (let ((direction (to-double-array normal)))
    (with-double-pointers ((pointer direction))
      (own-shape (with-out-handle (out)
                   (check-status (%shape-create-plane pointer (float constant 1d0) out)))
                 :plane))))

(defun make-convex-hull-shape (points)
  "The convex hull of POINTS, a flat sequence of x y z values."
  (let ((coordinates (to-double-array points)))
    (with-double-pointers ((pointer coordinates))
      (own-shape (with-out-handle (out)
                   (check-status (%shape-create-convex-hull pointer (floor (length coordinates) 3)
                                                            out)))
                 :convex-hull))))

(defun make-compound-shape (&optional children)
  "A compound of CHILDREN, a list of (shape pose) with POSE 7 reals in the
compound's frame."
  (let ((compound (own-shape (with-out-handle (out) (check-status (%shape-create-compound out)))
                             :compound)))
    (loop for (child pose) in children
          do (compound-shape-add compound child pose))
    compound))

(defun compound-shape-add (compound child pose)
  "Add the shape CHILD to the shape COMPOUND at POSE (7 reals)."
  (let ((values (to-double-array pose)))
    (with-double-pointers ((pointer values))
      (check-status (%shape-compound-add (collision-shape-handle compound)
                                         (collision-shape-handle child) pointer))))
  compound)

(defun shape-aabb (shape pose)
  "The bounding box of SHAPE at POSE: a double array min x y z, max x y z."
  (let ((values (to-double-array pose))
        (aabb (make-double-array 6)))
    (with-double-pointers ((pose-pointer values) (aabb-pointer aabb))
      (check-status (%shape-get-aabb (collision-shape-handle shape) pose-pointer aabb-pointer)))
    aabb))

;;; Meshes

(defstruct (triangle-mesh (:include foreign-resource)
                          (:constructor %make-triangle-mesh (handle path)))
  "The triangles of a mesh file, loaded through assimp and held by bullet-wrapper."
  (path "" :type string))

(setf (documentation 'triangle-mesh-path 'function) "The file the mesh was loaded from.")

(setf (documentation 'triangle-mesh-p 'function) "True for a `triangle-mesh'."
      (documentation 'triangle-mesh-handle 'function)
      "The mesh's bullet-wrapper handle, 0 once destroyed.")

(define-condition mesh-file-error (bullet-wrapper-error)
  ((path :initarg :path :reader mesh-file-error-path
         :documentation "The mesh file that is missing or unreadable."))
  (:documentation "A mesh file that does not exist or that assimp cannot read."))

(setf (documentation 'mesh-file-error-path 'function) "The mesh file that is missing or unreadable.")

(defun load-triangle-mesh (path &key (scale '(1 1 1)))
  "The mesh of the file PATH (STL, DAE, OBJ ...) with each vertex multiplied
by SCALE (a real, or three for x y z).  Signals a `mesh-file-error' naming
PATH when the file is missing or cannot be read."
  (let ((factors (to-double-array (if (realp scale) (list scale scale scale) scale)))
        (name (namestring path)))
    (with-double-pointers ((pointer factors))
      (cffi:with-foreign-object (out :uint64)
        (let ((status (%mesh-load name pointer out)))
          (cond ((zerop status))
                ((member status '(3 4))
                 (error 'mesh-file-error :path name :function '%mesh-load
                                         :status (intern (%status-name status) :keyword)
                                         :message (%last-error-message)))
                (t (signal-status status '%mesh-load))))
        (own-foreign-resource (%make-triangle-mesh (cffi:mem-ref out :uint64) name)
                              #'%mesh-destroy)))))

(defun destroy-triangle-mesh (mesh)
  "Drop the handle of MESH now; shapes made of it keep its triangles."
  (release-foreign-resource mesh #'%mesh-destroy '%mesh-destroy))

(defun triangle-mesh-counts (mesh)
  "The numbers of vertices and of triangles of MESH, as two values."
  (cffi:with-foreign-objects ((vertices :int32) (triangles :int32))
    (check-status (%mesh-counts (triangle-mesh-handle mesh) vertices triangles))
    (values (cffi:mem-ref vertices :int32) (cffi:mem-ref triangles :int32))))

(defun triangle-mesh-vertices (mesh)
  "The vertices of MESH, a double array x y z per vertex."
  (let ((vertices (make-double-array (* 3 (triangle-mesh-counts mesh)))))
    (with-double-pointers ((pointer vertices))
      (check-status (%mesh-data (triangle-mesh-handle mesh) pointer (cffi:null-pointer))))
    vertices))

(defun triangle-mesh-aabb (mesh)
  "The bounding box of MESH: a double array min x y z, max x y z."
  (let ((aabb (make-double-array 6)))
    (with-double-pointers ((pointer aabb))
      (check-status (%mesh-get-aabb (triangle-mesh-handle mesh) pointer)))
    aabb))

(defun make-triangle-mesh-shape (mesh)
  "A triangle mesh shape of MESH (for static and kinematic bodies)."
  (own-shape (with-out-handle (out)
               (check-status (%shape-create-triangle-mesh (triangle-mesh-handle mesh) out)))
             :triangle-mesh))

(defun make-mesh-hull-shape (mesh)
  "The convex hull of MESH's vertices as a shape."
  (own-shape (with-out-handle (out)
               (check-status (%shape-create-mesh-hull (triangle-mesh-handle mesh) out)))
             :mesh-hull))
