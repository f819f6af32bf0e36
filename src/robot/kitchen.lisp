;;;; The IAI kitchen's model and what the robot knows of it: its surfaces, the fridge and its door.

(in-package #:cram-xform.robot)

(defparameter *kitchen-urdf-pathname*
  (asdf:system-relative-pathname "cram-xform/robot" "urdf/kitchen.urdf")
  "The kitchen's URDF file.")

(defvar *kitchen-description* nil
  "The kitchen's `urdf-description', loaded by `kitchen-description' on first use.")

(defun kitchen-description ()
  "The kitchen's URDF description, loaded from `*kitchen-urdf-pathname*' once."
  (or *kitchen-description*
      (sb-thread:with-mutex (*pr2-description-lock*)
        (or *kitchen-description*
            (setf *kitchen-description* (ffi:load-urdf *kitchen-urdf-pathname*))))))

(defparameter *sink-counter-top* "iai_kitchen_sink_area_counter_top"
  "The sink counter's top surface link (a CounterTop).")

(defparameter *kitchen-island-surface* "kitchen_island_surface"
  "The kitchen island's top surface link (a CounterTop).")

(defparameter *fridge-door-joint* "iai_fridge_door_joint"
  "The fridge door's hinge: 0 closed, pi/2 open into the corridor.")

(defparameter *fridge-shelves*
  '("iai_fridge_bottom_shelf" "iai_fridge_middle_shelf" "iai_fridge_top_shelf")
  "The fridge's shelves, bottom to top; objects stand on them.")

(defun surface-top-height (link-name &key (description (kitchen-description)))
  "The height of the top of the surface link LINK-NAME (a box) of the kitchen
with its joints at zero: its frame's height plus half its box's thickness."
  (let* ((model (ffi:urdf-description-kinematic-model description))
         (poses (ffi:compute-link-poses model (ffi:make-joint-positions model)))
         (index (ffi:kinematic-link-index model link-name))
         (link (ffi:find-urdf-link description link-name))
         (box (find :box (ffi:urdf-link-collisions link) :key #'ffi:urdf-geometry-type)))
    (unless box
      (error "The kitchen link ~s has no box to stand things on." link-name))
    (+ (aref poses (+ (* 7 index) 2))
       (third (ffi:urdf-geometry-origin box))
       (/ (third (ffi:urdf-geometry-size box)) 2))))
