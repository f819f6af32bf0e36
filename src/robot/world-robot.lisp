;;;; The PR2, the kitchen and the objects in a btr world: spawning them, and the robot protocol for btr robots.

(in-package #:cram-xform.robot)

(defmethod robot-base-pose ((robot btr:robot-object))
  (btr:pose robot))

(defmethod robot-joint-position ((robot btr:robot-object) joint-name)
  (btr:joint-state robot joint-name))

(defparameter *robot-name* :pr2
  "The name `spawn-pr2' gives the robot unless told otherwise.")

(defparameter *kitchen-name* :kitchen
  "The name `spawn-kitchen' gives the kitchen unless told otherwise.")

(defun spawn-pr2 (&key (name *robot-name*) (pose (cl-tf:make-identity-pose))
                    (world btr:*current-bullet-world*))
  "Add the PR2 named NAME to WORLD with its base at POSE, its arms parked and
its grippers closed; returns the robot object."
  (btr:add-object world :urdf name pose
                  :urdf (pr2-description)
                  :joint-states (append (parked-arm-positions :left) (parked-arm-positions :right))))

(defun spawn-kitchen (&key (name *kitchen-name*) (world btr:*current-bullet-world*))
  "Add the kitchen named NAME to WORLD at the map's origin, doors and drawers
closed; returns the environment object."
  (btr:add-object world :urdf name (cl-tf:make-identity-pose) :urdf (kitchen-description)))

(defparameter *static-object-types* '(:tray)
  "The object types spawned as static triangle meshes rather than as dynamic
convex hulls: the tray is concave, and the objects it carries must stand on its
plate, inside its rim, not on its hull.  It is moved by attachment only.")

(defun object-type-mesh-file (type)
  "The mesh file of TYPE's visual."
  (ffi:urdf-geometry-mesh-file (first (ffi:urdf-link-visuals (object-type-link type)))))

(defun spawn-object (name type pose &key (world btr:*current-bullet-world*) color)
  "Add an object NAME of TYPE (one of `*object-types*') to WORLD at POSE, an item
of that type with its mesh and mass: a dynamic convex hull, or for the types
of `*static-object-types*' a static triangle mesh.  COLOR (r g b a) defaults to
the model's.  Returns the item."
  (let ((static (member type *static-object-types*)))
    (btr:add-object world :mesh name pose
                    :mesh (object-type-mesh-file type)
                    :mass (if static 0 (object-type-mass type))
                    :shape (if static :triangle-mesh :convex-hull)
                    :types (list type)
                    :color (or color (ffi:urdf-geometry-color
                                      (first (ffi:urdf-link-visuals (object-type-link type))))))))

(defparameter *optical-to-view-rotation*
  (cl-tf:make-quaternion 0.5d0 -0.5d0 0.5d0 0.5d0)
  "The rotation from an optical frame (z along the view, x right, y down) to a
btr camera's frame (x along the view, z up).")

(defun robot-camera (robot &key (width 320) (height 240) (fov-y 0.75d0))
  "A btr camera at ROBOT's head camera (`*camera-frame*'), looking where it looks."
  (let ((optical (robot-link-pose robot *camera-frame*)))
    (make-instance 'btr:camera
                   :pose (cl-tf:make-pose (cl-tf:origin optical)
                                          (cl-tf:q* (cl-tf:orientation optical)
                                                    *optical-to-view-rotation*))
                   :width width :height height :fov-y fov-y)))
