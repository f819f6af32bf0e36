;;;; Cameras and camera images of a world: RGB, depth and segmentation rendered off-screen, and PNGs of them.

(in-package #:cram-xform.world)

(defclass camera ()
  ((pose :initarg :pose :reader camera-pose
         :documentation "Where the camera is, a cl-tf pose; it looks along its +x axis, +z up.")
   (fov-y :initarg :fov-y :initform 0.75d0 :reader fov-y
          :documentation "The vertical field of view in radians.")
   (width :initarg :width :initform 320 :reader width
          :documentation "The image width in pixels.")
   (height :initarg :height :initform 240 :reader height
           :documentation "The image height in pixels.")
   (z-near :initarg :z-near :initform 0.05d0 :reader z-near
           :documentation "The nearest distance seen, in metres.")
   (z-far :initarg :z-far :initform 20d0 :reader z-far
          :documentation "The farthest distance seen, in metres."))
  (:documentation "A camera as in CRAM's bullet reasoning: a pose, a field of
view and an image size."))

(defmethod pose ((camera camera))
  (camera-pose camera))

(defun ensure-camera (camera)
  "CAMERA as a `camera': itself, or the default camera at the pose CAMERA."
  (if (typep camera 'camera)
      camera
      (make-instance 'camera :pose (ensure-pose camera))))

(defun camera-parameters (camera)
  "The camera array bullet-wrapper takes for CAMERA."
  (ffi:camera-array (pose->array (camera-pose camera)) (fov-y camera) (z-near camera)
                    (z-far camera)))

(defun world-renderer (world width height)
  "WORLD's renderer of WIDTH x HEIGHT images, made on first use."
  (let ((size (cons width height)))
    (or (cdr (assoc size (world-renderers world) :test #'equal))
        (let ((renderer (ffi:make-renderer width height)))
          (push (cons size renderer) (world-renderers world))
          renderer))))

(defstruct (camera-image (:constructor make-camera-image (width height rgb depth segmentation)))
  "What a camera saw: WIDTH x HEIGHT pixels, rows from the top; RGB 3 bytes per
pixel, DEPTH metres along the view axis (0: nothing), SEGMENTATION the object
id per pixel (0: nothing).  Images not asked for are NIL."
  width height rgb depth segmentation)

(setf (documentation 'camera-image-width 'function) "The image width in pixels."
      (documentation 'camera-image-height 'function) "The image height in pixels."
      (documentation 'camera-image-rgb 'function) "The RGB bytes, or NIL."
      (documentation 'camera-image-depth 'function) "The depths in metres, or NIL."
      (documentation 'camera-image-segmentation 'function) "The object ids, or NIL.")

(defun render-camera-view (world camera &key (outputs '(:rgb :depth :segmentation)))
  "What CAMERA (a `camera', or a pose for the default camera) sees of WORLD, as
a `camera-image' holding the images OUTPUTS lists."
  (let* ((camera (ensure-camera camera))
         (renderer (world-renderer world (width camera) (height camera))))
    (ffi:render-view renderer (physics-world world) (camera-parameters camera) :outputs outputs)
    (make-camera-image (width camera) (height camera)
                       (and (member :rgb outputs) (ffi:renderer-rgb renderer))
                       (and (member :depth outputs) (ffi:renderer-depth renderer))
                       (and (member :segmentation outputs) (ffi:renderer-segmentation renderer)))))

(defun segmentation-object (world id)
  "The object of WORLD whose pixels carry the segmentation id ID, or NIL."
  (find id (objects world) :key #'object-id))

(defun save-camera-view-png (world camera pathname)
  "Write what CAMERA (a `camera', or a pose for the default camera) sees of WORLD
to the PNG file PATHNAME; returns PATHNAME."
  (let ((image (render-camera-view world camera :outputs '(:rgb))))
    (write-png pathname (camera-image-rgb image) (camera-image-width image)
               (camera-image-height image))))

(setf (documentation 'camera-pose 'function) "The camera's pose; it looks along its +x axis."
      (documentation 'fov-y 'function) "The camera's vertical field of view in radians."
      (documentation 'width 'function) "The camera's image width in pixels."
      (documentation 'height 'function) "The camera's image height in pixels."
      (documentation 'z-near 'function) "The nearest distance the camera sees."
      (documentation 'z-far 'function) "The farthest distance the camera sees.")
