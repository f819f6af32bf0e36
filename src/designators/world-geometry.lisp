;;;; The world as location reasoning sees it: the robot, the environments, their collision boxes, surfaces and objects' extents.

(in-package #:cram-xform.designators)

(defparameter *robot-name* :pr2
  "The name of the robot object in the world whose base poses location
designators (reachable-for, visible-for) describe and whose collisions the
base collision validator checks.")

(defparameter *floor-links* '("floor")
  "The names of environment links the robot stands on: they are no obstacles.")

(defparameter *floor-clearance* 0.02d0
  "Geometry whose top is at most this high (m) is floor, not an obstacle.")

(defun current-world ()
  "The current world; a `designator-error' when there is none."
  (or btr:*current-bullet-world*
      (error 'designator-error
             :description "Location reasoning needs a world: btr:*current-bullet-world* is NIL")))

(defun world-robot (&optional (world (current-world)))
  "The robot object of WORLD (named `*robot-name*'), or NIL."
  (btr:object world *robot-name*))

(defun robot-carried-objects (world)
  "The robot of WORLD and every object following it, directly or through others."
  (let ((robot (world-robot world)))
    (labels ((collect (object)
               (cons object
                     (loop for name in (btr:attached-objects object)
                           for child = (btr:object world name)
                           when child append (collect child)))))
      (and robot (collect robot)))))

(defun environment-objects (&optional (world (current-world)))
  "The URDF objects of WORLD other than the robot: the kitchen and its like."
  (remove-if (lambda (object)
               (or (not (typep object 'btr:robot-object))
                   (eql (btr:name object) *robot-name*)))
             (btr:objects world)))

;;; Boxes: the oriented boxes of collision geometry, in the world.

(defstruct (world-box (:constructor make-world-box (pose size-x size-y size-z)))
  "A box in the world: the cl-tf POSE of its centre and its edge lengths."
  (pose nil :type cl-tf:pose)
  (size-x 0d0 :type double-float)
  (size-y 0d0 :type double-float)
  (size-z 0d0 :type double-float))

(defvar *mesh-extents* (make-hash-table :test #'equal)
  "The bounding boxes of mesh files, by (file scale): 6 doubles in the mesh's frame.")

(defvar *mesh-extents-lock* (sb-thread:make-mutex :name "designator mesh extents")
  "Serialises the filling of `*mesh-extents*'.")

(defun mesh-extent (file scale)
  "The bounding box of the mesh FILE scaled by SCALE, 6 doubles min x y z max x y z."
  (sb-thread:with-mutex (*mesh-extents-lock*)
    (or (gethash (list file scale) *mesh-extents*)
        (setf (gethash (list file scale) *mesh-extents*)
              (let ((mesh (ffi:load-triangle-mesh file :scale scale)))
                (unwind-protect (copy-seq (ffi:triangle-mesh-aabb mesh))
                  (ffi:destroy-triangle-mesh mesh)))))))

(defun geometry-box (geometry link-pose)
  "The `world-box' enclosing the `ffi:urdf-geometry' GEOMETRY of a link at LINK-POSE."
  (let ((pose (cl-tf:transform-pose (cl-tf:pose->transform link-pose)
                                    (cl-tf:list->pose (ffi:urdf-geometry-origin geometry))))
        (size (ffi:urdf-geometry-size geometry)))
    (ecase (ffi:urdf-geometry-type geometry)
      (:box (destructuring-bind (x y z) size
              (make-world-box pose (float x 1d0) (float y 1d0) (float z 1d0))))
      (:cylinder (destructuring-bind (radius length) size
                   (make-world-box pose (* 2d0 radius) (* 2d0 radius) (float length 1d0))))
      (:sphere (let ((diameter (* 2d0 (first size))))
                 (make-world-box pose diameter diameter diameter)))
      (:mesh
       (if (ffi:urdf-geometry-mesh-found-p geometry)
           (let ((extent (mesh-extent (ffi:urdf-geometry-mesh-file geometry)
                                      (ffi:urdf-geometry-mesh-scale geometry))))
             (make-world-box (cl-tf:transform-pose
                              (cl-tf:pose->transform pose)
                              (cl-tf:make-pose (cl-tf:make-3d-vector
                                                (* 0.5d0 (+ (aref extent 0) (aref extent 3)))
                                                (* 0.5d0 (+ (aref extent 1) (aref extent 4)))
                                                (* 0.5d0 (+ (aref extent 2) (aref extent 5))))
                                               (cl-tf:make-identity-rotation)))
                             (- (aref extent 3) (aref extent 0))
                             (- (aref extent 4) (aref extent 1))
                             (- (aref extent 5) (aref extent 2))))
           (error 'designator-error
                  :description (format nil "The collision mesh ~a of a link is missing, so its extent is unknown"
                                       (ffi:urdf-geometry-mesh-uri geometry))))))))

(defun link-boxes (object link)
  "The `world-box'es of the collision geometry of the `ffi:urdf-link' LINK of the URDF OBJECT."
  (let ((link-pose (btr:link-pose object (ffi:urdf-link-name link))))
    (mapcar (lambda (geometry) (geometry-box geometry link-pose))
            (ffi:urdf-link-collisions link))))

(defun box-corners (box)
  "The eight corners of BOX in the world, as cl-tf 3d-vectors."
  (let ((transform (cl-tf:pose->transform (world-box-pose box)))
        (hx (* 0.5d0 (world-box-size-x box)))
        (hy (* 0.5d0 (world-box-size-y box)))
        (hz (* 0.5d0 (world-box-size-z box))))
    (loop for sx in '(-1 1)
          append (loop for sy in '(-1 1)
                       append (loop for sz in '(-1 1)
                                    collect (cl-tf:transform-point
                                             transform
                                             (cl-tf:make-3d-vector (* sx hx) (* sy hy) (* sz hz))))))))

(defun box-extent (box)
  "The axis-aligned bounding box of BOX: a list min-x min-y min-z max-x max-y max-z."
  (let ((corners (box-corners box)))
    (flet ((bound (combine key) (reduce combine corners :key key)))
      (list (bound #'min #'cl-tf:x) (bound #'min #'cl-tf:y) (bound #'min #'cl-tf:z)
            (bound #'max #'cl-tf:x) (bound #'max #'cl-tf:y) (bound #'max #'cl-tf:z)))))

(defun object-extents (object)
  "The axis-aligned bounding boxes (lists min-x min-y min-z max-x max-y max-z)
of OBJECT's bodies: of each collision geometry for URDF objects (a compound
link's parts one by one), of each body otherwise."
  (if (typep object 'btr:robot-object)
      (loop for link across (ffi:urdf-description-links (btr:urdf object))
            append (mapcar #'box-extent (link-boxes object link)))
      (let ((bodies (btr:object-bodies object)))
        (when (plusp (length bodies))
          (let ((aabbs (ffi:bodies-aabbs bodies)))
            (loop for start from 0 below (length aabbs) by 6
                  collect (coerce (subseq aabbs start (+ start 6)) 'list)))))))

(defun merged-extent (extents)
  "The axis-aligned box enclosing every box of EXTENTS, or NIL when there are none."
  (when extents
    (list (reduce #'min extents :key #'first) (reduce #'min extents :key #'second)
          (reduce #'min extents :key #'third) (reduce #'max extents :key #'fourth)
          (reduce #'max extents :key #'fifth) (reduce #'max extents :key #'sixth))))

(defun object-extent (object)
  "The axis-aligned box enclosing OBJECT, a list min-x min-y min-z max-x max-y max-z."
  (merged-extent (object-extents object)))

;;; Obstacles on the floor, for the costmaps' occupancy.

(defun floor-obstacle-extents (&optional (world (current-world)))
  "The axis-aligned boxes of the geometry of WORLD the robot's base cannot
stand on: every object's, leaving out the robot and what it carries, the
`*floor-links*' and geometry no higher than `*floor-clearance*'."
  (let ((carried (robot-carried-objects world)))
    (loop for object in (btr:objects world)
          unless (member object carried)
            append (remove-if (lambda (extent) (<= (sixth extent) *floor-clearance*))
                              (if (typep object 'btr:robot-object)
                                  (loop for link across (ffi:urdf-description-links (btr:urdf object))
                                        unless (member (ffi:urdf-link-name link) *floor-links*
                                                       :test #'string=)
                                          append (mapcar #'box-extent (link-boxes object link)))
                                  (object-extents object))))))

(defun floor-extents (&optional (world (current-world)))
  "The axis-aligned boxes of the `*floor-links*' of WORLD's environments: the
floor the robot can stand on."
  (loop for object in (environment-objects world)
        append (loop for link across (ffi:urdf-description-links (btr:urdf object))
                     when (member (ffi:urdf-link-name link) *floor-links* :test #'string=)
                       append (mapcar #'box-extent (link-boxes object link)))))

;;; Surfaces to put things on.

(defparameter *surface-types*
  '(("CounterTop" "iai_kitchen_sink_area_counter_top" "kitchen_island_surface"
     "oven_area_counter_top")
    ("Table" "table_area_main"))
  "The semantic types of environment surfaces and the links that have them,
as (type link-name...): the part of CRAM's semantic map (on \"CounterTop\")
needs.")

(defstruct (surface (:constructor make-surface (link object box)))
  "A surface to put things on: the LINK (its name) of the environment OBJECT
and the `world-box' BOX whose top face it is."
  (link "" :type string)
  (object nil)
  (box nil :type world-box))

(setf (documentation 'surface-link 'function)
      "The name of the environment link whose top the surface SURFACE is."
      (documentation 'surface-object 'function)
      "The environment object (the kitchen) whose link the surface SURFACE is.")

(defun surface-top-z (surface)
  "The height of SURFACE's top face centre in the world."
  (let ((box (surface-box surface)))
    (cl-tf:z (cl-tf:transform-point (cl-tf:pose->transform (world-box-pose box))
                                    (cl-tf:make-3d-vector 0 0 (* 0.5d0 (world-box-size-z box)))))))

(defun find-link-object (link-name world)
  "The environment object of WORLD that has the link LINK-NAME, or NIL."
  (find-if (lambda (object)
             (member link-name (btr:link-names object) :test #'string=))
           (environment-objects world)))

(defun find-surface (link-name &optional (world (current-world)))
  "The `surface' of the environment link LINK-NAME of WORLD: the top of its
highest collision box; a `designator-error' when no environment has the link
or the link has no box to put things on."
  (let ((object (find-link-object link-name world)))
    (unless object
      (error 'designator-error
             :description (format nil "No environment in the world has a link named ~s" link-name)))
    (let* ((link (ffi:find-urdf-link (btr:urdf object) link-name))
           (link-pose (btr:link-pose object link-name))
           (boxes (loop for geometry in (ffi:urdf-link-collisions link)
                        when (eq (ffi:urdf-geometry-type geometry) :box)
                          collect (geometry-box geometry link-pose))))
      (unless boxes
        (error 'designator-error
               :description (format nil "The link ~s of ~s has no collision box to put things on"
                                    link-name (btr:name object))))
      (let ((surfaces (mapcar (lambda (box) (make-surface link-name object box)) boxes)))
        (first (sort surfaces #'> :key #'surface-top-z))))))

(defun surface-type-links (type)
  "The link names `*surface-types*' lists for the surface TYPE (a string or
symbol, compared without case)."
  (rest (assoc (string type) *surface-types* :test #'string-equal)))

;;; Objects' extents, for placing them.

(defun object-footprint (object)
  "How much room OBJECT needs on a surface, as three values: the radius
around its origin that its extent covers horizontally, how far its extent
reaches below its origin, and its height."
  (let ((extent (object-extent object))
        (origin (cl-tf:origin (btr:pose object))))
    (if extent
        (destructuring-bind (min-x min-y min-z max-x max-y max-z) extent
          (values (sqrt (+ (expt (max (- (cl-tf:x origin) min-x) (- max-x (cl-tf:x origin))) 2)
                           (expt (max (- (cl-tf:y origin) min-y) (- max-y (cl-tf:y origin))) 2)))
                  (max 0d0 (- (cl-tf:z origin) min-z))
                  (- max-z min-z)))
        (values 0d0 0d0 0d0))))
