;;;; Visibility by rendering: the fraction of an object's pixels a camera sees, and the objects occluding it.

(in-package #:cram-xform.world)

(defparameter *visibility-threshold* 0.5d0
  "The fraction of an object's pixels that must be seen for it to count as visible.")

(defstruct (object-visibility (:constructor make-object-visibility (percentage occluding-objects)))
  "How much of an object a camera sees: PERCENTAGE, the fraction (0 to 1) of its
pixels seen, and OCCLUDING-OBJECTS, the objects in front of it."
  (percentage 0d0 :type double-float)
  (occluding-objects '() :type list))

(setf (documentation 'object-visibility-percentage 'function)
      "The fraction of the object's pixels the camera sees, 0 to 1."
      (documentation 'object-visibility-occluding-objects 'function)
      "The objects hiding parts of the object from the camera.")

(defun calculate-object-visibility (world camera object)
  "How much of OBJECT (an object or a name) CAMERA (a `camera', or a pose for the
default camera) sees in WORLD, as an `object-visibility', as CRAM's function of
that name: the object's pixels in the scene over its pixels with nothing
else drawn."
  (let* ((object (find-object object world))
         (camera (ensure-camera camera))
         (renderer (world-renderer world (width camera) (height camera))))
    (multiple-value-bind (visible total occluders)
        (ffi:object-visibility-counts renderer (physics-world world) (camera-parameters camera)
                                      (object-id object))
      (make-object-visibility (if (plusp total) (min 1d0 (/ visible total 1d0)) 0d0)
                              (loop for id in occluders
                                    for occluder = (segmentation-object world id)
                                    when occluder collect occluder)))))

(defun object-visible-p (world camera object &optional (threshold *visibility-threshold*))
  "True when CAMERA sees at least THRESHOLD of OBJECT's pixels in WORLD."
  (>= (object-visibility-percentage (calculate-object-visibility world camera object))
      threshold))

(defun occluding-objects (world camera object &optional (threshold *visibility-threshold*))
  "The objects hiding OBJECT from CAMERA in WORLD when less than THRESHOLD of it is seen."
  (let ((visibility (calculate-object-visibility world camera object)))
    (when (< (object-visibility-percentage visibility) threshold)
      (object-visibility-occluding-objects visibility))))
