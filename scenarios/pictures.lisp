;;;; Pictures of the kitchen from above, as PNG files, for a run's start and end.

(in-package #:cram-xform.scenarios)

(defparameter *picture-camera-pose*
  (cl-tf:make-pose (cl-tf:make-3d-vector 0.1d0 0.5d0 6.5d0)
                   (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 1 0) (/ pi 2)))
  "Where the camera of the kitchen pictures is: above the room's centre,
looking down.")

(defparameter *picture-width* 640 "The width in pixels of the kitchen pictures.")
(defparameter *picture-height* 480 "The height in pixels of the kitchen pictures.")

(defun save-kitchen-picture (pathname &key (world btr:*current-bullet-world*))
  "Write a PNG of WORLD seen from `*picture-camera-pose*' to PATHNAME
(its directories made when missing); returns PATHNAME."
  (ensure-directories-exist pathname)
  (btr:save-camera-view-png world
                            (make-instance 'btr:camera :pose *picture-camera-pose*
                                                       :width *picture-width*
                                                       :height *picture-height*
                                                       :fov-y 0.9d0)
                            pathname)
  pathname)
