;;;; The perception process module: detecting objects in the head camera's view by rendering, and resolving their designators.

(in-package #:cram-xform.robot)

;;; An object is seen when it is of the designator's type (and has its name,
;;; if the designator names one), lies in the camera's view cone, and
;;; rendering shows at least `*perception-visibility-threshold*' of its pixels
;;; (the fraction of the object the camera would see with nothing in front of
;;; it).  Each object seen is then missed with `*perception-miss-probability*',
;;; drawn from *random-state*, in the world's order of objects.  The images
;;; are small: they only need enough pixels to tell a fraction.
;;;
;;; What an object carries (the objects attached to it, as those put on a
;;; tray) is part of what the camera sees of it, not something in front of
;;; it: a tray with a cup on it is still a tray in plain view.  Rendered with
;;; its load, a tray with three objects on it showed a fifth to a third of
;;; its pixels and was not found where it stood, so the load is left out of
;;; the picture while the carrier's visibility is rendered.  Objects that
;;; merely stand in front of it still hide it.

(def-process-module perception (detect)
  "Carries out detecting motions: finds the objects a designator describes in the camera's view.")

(defparameter *perception-image-width* 160
  "The width in pixels of the images perception renders.")

(defparameter *perception-image-height* 120
  "The height in pixels of the images perception renders.")

(defparameter *perception-visibility-threshold* 0.5d0
  "The fraction of an object's pixels the camera must see for perception to detect it.")

(defparameter *perception-miss-probability* 0d0
  "The chance that perception misses an object it sees, drawn from *random-state*.")

(defun perception-camera (robot)
  "The btr camera perception renders from: ROBOT's head camera at the perception image size."
  (robot-camera robot :width *perception-image-width* :height *perception-image-height*))

(defun object-radius (object)
  "The radius of a sphere around OBJECT's frame that holds it."
  (let ((type (btr:item-type object)))
    (if (member type *object-types*)
        (multiple-value-bind (minimum maximum) (object-type-bounds type)
          (sqrt (loop for low in minimum
                      for high in maximum
                      sum (expt (max (abs low) (abs high)) 2))))
        (let ((box (ffi:body-aabb (aref (btr:object-bodies object) 0))))
          (/ (sqrt (loop for axis below 3 sum (expt (- (aref box (+ 3 axis)) (aref box axis)) 2)))
             2)))))

(defun camera-axis-angle (camera point)
  "The angle between CAMERA's view axis and the direction from it to POINT."
  (let ((local (cl-tf:transform-point (cl-tf:transform-inv (cl-tf:pose->transform (btr:camera-pose camera)))
                                      point)))
    (atan (sqrt (+ (expt (cl-tf:y local) 2) (expt (cl-tf:z local) 2))) (cl-tf:x local))))

(defun in-view-cone-p (camera object)
  "True when OBJECT may be in CAMERA's view: its bounding sphere reaches into
the cone around the view axis that holds the image's corners."
  (let* ((point (cl-tf:origin (btr:pose object)))
         (distance (cl-tf:v-dist point (cl-tf:origin (btr:camera-pose camera))))
         (radius (object-radius object))
         (half-height (tan (/ (btr:fov-y camera) 2)))
         (half-width (* half-height (/ (btr:width camera) (btr:height camera))))
         (cone (atan (sqrt (+ (expt half-height 2) (expt half-width 2))))))
    (or (<= distance radius)
        (<= (camera-axis-angle camera point) (+ cone (asin (min 1d0 (/ radius distance))))))))

(defun described-objects (designator world)
  "The items of WORLD the object DESIGNATOR describes: of its type and name,
when it has them; in the world's order."
  (let ((type (desig:desig-prop-value designator :type))
        (name (desig:desig-prop-value designator :name)))
    (remove-if-not (lambda (object)
                     (and (typep object 'btr:item)
                          (or (null type) (member type (btr:item-types object)))
                          (or (null name) (equal name (btr:name object)))))
                   (btr:objects world))))

(defun call-with-objects-undrawn (objects function)
  "Call FUNCTION with the bodies of the world OBJECTS left out of every
rendering (they still collide); they are drawn again afterwards."
  (flet ((set-drawn (drawn)
           (dolist (object objects)
             (loop for body across (btr:object-bodies object)
                   do (ffi:set-body-visible body drawn)))))
    (unwind-protect
         (progn (set-drawn nil)
                (funcall function))
      (set-drawn t))))

(defun carrier-visibility-fraction (world camera object)
  "The fraction of the world OBJECT's pixels CAMERA sees in WORLD, the
objects it carries (see `carried-objects') not counted as hiding it."
  (call-with-objects-undrawn
   (carried-objects object)
   (lambda ()
     (btr:object-visibility-percentage (btr:calculate-object-visibility world camera object)))))

(defun visible-objects (designator robot)
  "The objects DESIGNATOR describes that ROBOT's camera sees, as a list of
(object . fraction seen), in the world's order; what an object carries does
not hide it."
  (let ((world (btr:world robot))
        (camera (perception-camera robot)))
    (loop for object in (described-objects designator world)
          for fraction = (and (in-view-cone-p camera object)
                              (carrier-visibility-fraction world camera object))
          when (and fraction (>= fraction *perception-visibility-threshold*))
            collect (cons object fraction))))

(defun detected-objects (designator robot)
  "The objects ROBOT's perception detects for DESIGNATOR: those it sees, less
the ones it misses, the most central first."
  (let* ((camera (perception-camera robot))
         (seen (mapcar #'car (visible-objects designator robot)))
         (detected (if (plusp *perception-miss-probability*)
                       (remove-if (lambda (object)
                                    (declare (ignore object))
                                    (< (random 1d0) *perception-miss-probability*))
                                  seen)
                       seen)))
    (stable-sort detected #'<
                 :key (lambda (object) (camera-axis-angle camera (cl-tf:origin (btr:pose object)))))))

(defun perceived-designator (designator object)
  "Resolve the object DESIGNATOR to the world OBJECT, seen now where it is:
a new designator with its name, type and pose stamped with the projection
time, equated to DESIGNATOR."
  (desig:resolve-object-designator designator
                                   :name (btr:name object)
                                   :type (or (desig:desig-prop-value designator :type)
                                             (btr:item-type object))
                                   :pose (map-pose (btr:pose object))
                                   :timestamp (projection-time-now)))

(defun detect (designator)
  "Detect the objects the object DESIGNATOR describes in the projected
robot's camera view.  Returns the resolved designator of the most central one
(for a designator made with `all', the list of them all, each equated to
DESIGNATOR); fails with object-not-found when none is detected."
  (let* ((robot (projected-robot))
         (detected (detected-objects designator robot))
         (type (desig:desig-prop-value designator :type)))
    (unless detected
      (motion-failed 'common-fail:object-not-found
                     :duration (perception-duration)
                     :properties (list :object-type type :detected '())
                     :object designator
                     :description (format nil "Perception did not see ~a" designator)))
    (motion-done (perception-duration)
                 :object-type type :detected (mapcar #'btr:name detected))
    (if (eq (desig:quantifier designator) :all)
        (mapcar (lambda (object) (perceived-designator designator object)) detected)
        (perceived-designator designator (first detected)))))
