;;;; Off-screen renderers: RGB, depth and segmentation images of a physics world, and object visibility.

(in-package #:cram-xform.ffi)

;;; A camera crosses the boundary as a double array of `+camera-doubles+': its
;;; pose (looking along +x, +z up), vertical field of view, near and far distance.

(defun camera-array (pose field-of-view near far)
  "The camera array of POSE (7 reals), FIELD-OF-VIEW (rad), NEAR and FAR (m)."
  (let ((camera (make-double-array +camera-doubles+)))
    (replace camera (to-double-array pose))
    (setf (aref camera 7) (float field-of-view 1d0)
          (aref camera 8) (float near 1d0)
          (aref camera 9) (float far 1d0))
    camera))

(defun set-body-object-id (body object-id)
  "Give BODY the OBJECT-ID (0 .. 2^24-1) its pixels carry in segmentations."
  (check-status (%body-set-object-id body object-id)))

(defun body-object-id (body)
  "The object id of BODY's pixels in segmentations."
  (cffi:with-foreign-object (id :int32)
    (check-status (%body-get-object-id body id))
    (cffi:mem-ref id :int32)))

(defun set-body-color (body rgba)
  "Colour BODY with RGBA (four reals in 0..1)."
  (let ((values (to-double-array rgba)))
    (with-double-pointers ((pointer values))
      (check-status (%body-set-color body pointer)))))

(defun set-body-visible (body visible)
  "Draw BODY when VISIBLE is true, never otherwise (it still collides)."
  (check-status (%body-set-visible body (if visible 1 0))))

(defstruct (renderer (:include foreign-resource)
                     (:constructor %make-renderer (handle width height)))
  "An off-screen OSMesa renderer of images WIDTH x HEIGHT."
  (width 0 :type fixnum)
  (height 0 :type fixnum))

(setf (documentation 'renderer-width 'function) "The width of the renderer's images in pixels."
      (documentation 'renderer-height 'function) "The height of the renderer's images in pixels.")

(setf (documentation 'renderer-p 'function) "True for a `renderer'."
      (documentation 'renderer-handle 'function)
      "The renderer's bullet-wrapper handle, 0 once destroyed.")

(defun make-renderer (width height)
  "A new off-screen renderer of images WIDTH x HEIGHT, freed by
`destroy-renderer' or, failing that, when it becomes garbage."
  (own-foreign-resource
   (%make-renderer (with-out-handle (out) (check-status (%renderer-create width height out)))
                   width height)
   #'%renderer-destroy))

(defun destroy-renderer (renderer)
  "Free RENDERER now (a second call does nothing)."
  (release-foreign-resource renderer #'%renderer-destroy '%renderer-destroy))

(defmacro with-renderer ((variable width height) &body body)
  "Run BODY with VARIABLE bound to a new renderer of WIDTH x HEIGHT, destroyed when BODY exits."
  `(let ((,variable (make-renderer ,width ,height)))
     (unwind-protect (progn ,@body)
       (destroy-renderer ,variable))))

(defun render-outputs-code (outputs)
  "The bits of OUTPUTS, a list of :rgb, :depth and :segmentation."
  (loop for output in outputs
        sum (ecase output (:rgb 1) (:depth 2) (:segmentation 4))))

(defun render-view (renderer world camera &key (outputs '(:rgb)) (only-object-id 0))
  "Render the physics world WORLD with RENDERER from CAMERA (a `camera-array')
into the images OUTPUTS lists (:rgb, :depth, :segmentation), drawing only the
bodies of ONLY-OBJECT-ID when it is positive."
  (with-double-pointers ((pointer camera))
    (check-status (%renderer-render (renderer-handle renderer) (physics-world-handle world)
                                    pointer (render-outputs-code outputs) only-object-id))))

(defun renderer-pixel-count (renderer)
  "How many pixels RENDERER's images have."
  (* (renderer-width renderer) (renderer-height renderer)))

(defun renderer-rgb (renderer)
  "The last rendered RGB image: 3 bytes per pixel, rows from the top."
  (let ((image (make-array (* 3 (renderer-pixel-count renderer)) :element-type '(unsigned-byte 8))))
    (cffi:with-pointer-to-vector-data (pointer image)
      (check-status (%renderer-read-rgb (renderer-handle renderer) pointer)))
    image))

(defun renderer-depth (renderer)
  "The last rendered depth image: metres along the view axis per pixel, 0 where nothing is."
  (let ((image (make-array (renderer-pixel-count renderer) :element-type 'single-float)))
    (cffi:with-pointer-to-vector-data (pointer image)
      (check-status (%renderer-read-depth (renderer-handle renderer) pointer)))
    image))

(defun renderer-segmentation (renderer)
  "The last rendered segmentation: the object id seen at each pixel, 0 where nothing is."
  (let ((image (make-array (renderer-pixel-count renderer) :element-type '(signed-byte 32))))
    (cffi:with-pointer-to-vector-data (pointer image)
      (check-status (%renderer-read-segmentation (renderer-handle renderer) pointer)))
    image))

(defun renderer-statistics (renderer)
  "How many bodies and triangles RENDERER's last render drew, as two values."
  (cffi:with-foreign-objects ((bodies :int32) (triangles :int64))
    (check-status (%renderer-statistics (renderer-handle renderer) bodies triangles))
    (values (cffi:mem-ref bodies :int32) (cffi:mem-ref triangles :int64))))

(defun object-visibility-counts (renderer world camera object-id)
  "How much of the object with OBJECT-ID CAMERA sees in WORLD, by rendering:
its visible pixels, its pixels with nothing in front of it, and the list of
the object ids occluding it, as three values."
  (with-double-pointers ((pointer camera))
    (cffi:with-foreign-object (visibility '(:struct visibility-info))
      (let ((capacity 64))
        (loop
          (cffi:with-foreign-object (occluders :int32 capacity)
            (check-status (%renderer-object-visibility (renderer-handle renderer)
                                                       (physics-world-handle world) pointer
                                                       object-id capacity occluders visibility))
            (cffi:with-foreign-slots ((visible-pixels object-pixels occluder-count) visibility
                                      (:struct visibility-info))
              (when (<= occluder-count capacity)
                (return (values visible-pixels object-pixels
                                (loop for i below occluder-count
                                      collect (cffi:mem-aref occluders :int32 i)))))
              (setf capacity occluder-count))))))))
