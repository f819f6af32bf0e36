;;;; Worlds: the physics world with its named objects, the current world, making and destroying worlds.

(in-package #:cram-xform.world)

(defvar *current-bullet-world* nil
  "The world functions use when they are not given one, as in CRAM.")

(defclass bt-reasoning-world ()
  ((physics-world :initform (ffi:make-physics-world) :reader physics-world
                  :documentation "The Bullet world holding the objects' bodies.")
   (objects :initform (make-hash-table :test #'equal) :reader object-table
            :documentation "The objects by name.")
   (object-order :initform '() :accessor object-order
                 :documentation "The objects, the latest added first.")
   (body-owners :initform (make-hash-table) :reader body-owners
                :documentation "The object each body handle belongs to.")
   (next-object-id :initform 1 :accessor next-object-id
                   :documentation "The segmentation id the next new object gets.")
   (renderers :initform '() :accessor world-renderers
              :documentation "Off-screen renderers made for this world, by image size."))
  (:documentation "A projection world as in CRAM's bullet reasoning: a physics
world and the named objects in it."))

(defvar *live-worlds* (make-hash-table :test 'eq :weakness :key :synchronized t)
  "The worlds not destroyed yet (weakly: a world that became garbage is gone).")

(defmethod initialize-instance :after ((world bt-reasoning-world) &key gravity)
  (when gravity
    (setf (ffi:physics-world-gravity (physics-world world)) gravity))
  (setf (gethash world *live-worlds*) t))

(defun make-world (&key gravity)
  "A new, empty world (GRAVITY three reals, by default 0 0 -9.81).  Its native
side is freed by `destroy-world' or, failing that, when it becomes garbage."
  (make-instance 'bt-reasoning-world :gravity gravity))

(defun destroy-world (world)
  "Free WORLD's bodies and renderers now; WORLD may not be used after."
  (remhash world *live-worlds*)
  (dolist (entry (world-renderers world))
    (ffi:destroy-renderer (cdr entry)))
  (setf (world-renderers world) '())
  (ffi:destroy-physics-world (physics-world world))
  (dolist (object (object-order world))
    (setf (slot-value object 'world) nil))
  (clrhash (object-table world))
  (clrhash (body-owners world))
  (setf (object-order world) '())
  (values))

(defun live-worlds ()
  "The worlds made and not destroyed yet (and not garbage)."
  (loop for world being the hash-keys of *live-worlds* collect world))

(defmacro with-current-bullet-world (world &body body)
  "Run BODY with `*current-bullet-world*' bound to WORLD."
  `(let ((*current-bullet-world* ,world))
     ,@body))

(defmacro with-new-world ((variable &rest arguments) &body body)
  "Run BODY with VARIABLE and `*current-bullet-world*' bound to a new world
(made with ARGUMENTS, as `make-world' takes them), destroyed when BODY exits."
  `(let ((,variable (make-world ,@arguments)))
     (unwind-protect
          (with-current-bullet-world ,variable ,@body)
       (destroy-world ,variable))))

(defun objects (&optional (world *current-bullet-world*))
  "The objects of WORLD in the order they were added."
  (reverse (object-order world)))

(defun object (world name)
  "The object of WORLD named NAME, or NIL (as CRAM's btr:object)."
  (values (gethash name (object-table world))))

(defun find-object (name &optional (world *current-bullet-world*))
  "The object of WORLD named NAME; an `unknown-object-error' when there is none.
NAME may also be an object, which is returned."
  (if (typep name 'object)
      name
      (or (gethash name (object-table world))
          (error 'unknown-object-error :name name))))

(defun body-owner (world body)
  "The object of WORLD whose body BODY (a handle) is, or NIL."
  (values (gethash body (body-owners world))))

(defun world-gravity (&optional (world *current-bullet-world*))
  "The gravity of WORLD, a cl-tf 3d-vector."
  (let ((gravity (ffi:physics-world-gravity (physics-world world))))
    (cl-tf:make-3d-vector (aref gravity 0) (aref gravity 1) (aref gravity 2))))

(setf (documentation 'physics-world 'function)
      "The `ffi:physics-world' holding the world's bodies.")
