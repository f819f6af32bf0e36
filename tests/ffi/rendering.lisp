;;;; Tests of src/ffi/rendering.lisp: RGB, depth and segmentation images, culling and visibility.

(in-package #:cram-xform.ffi.tests)

(def-suite rendering :in ffi
  :description "Off-screen rendering of physics worlds.")

(in-suite rendering)

(defparameter *test-camera*
  (ffi:camera-array (pose-at 0 0 0.5d0) (/ pi 3) 0.05d0 20)
  "A camera at 0 0 0.5 looking along +x with a 60 degree vertical field of view.")

(defun add-box (world object-id x y z &key (size 0.2d0))
  "Add a static cube of SIZE at X Y Z with OBJECT-ID to WORLD; returns its body."
  (let ((body (ffi:make-rigid-body world (ffi:make-box-shape size size size)
                                   :pose (pose-at x y z))))
    (ffi:set-body-object-id body object-id)
    body))

(defun pixel (image renderer row column &optional (channels 1))
  "The CHANNELS values of IMAGE at ROW and COLUMN of RENDERER's images, as a list."
  (let ((start (* channels (+ column (* row (ffi:renderer-width renderer))))))
    (coerce (subseq image start (+ start channels)) 'list)))

(test the-segmentation-shows-the-box-in-front-of-the-camera
  (ffi:with-physics-world (world)
    (add-box world 7 2 0 0.5d0)
    (ffi:with-renderer (renderer 64 48)
      (ffi:render-view renderer world *test-camera* :outputs '(:segmentation))
      (let ((segmentation (ffi:renderer-segmentation renderer)))
        (is (equal '(7) (pixel segmentation renderer 24 32)))
        (is (equal '(0) (pixel segmentation renderer 0 0)))
        (is (< 0 (count 7 segmentation) (* 64 48)))))))

(test the-depth-is-the-distance-along-the-view-axis
  (ffi:with-physics-world (world)
    (add-box world 7 2 0 0.5d0)
    (ffi:with-renderer (renderer 64 48)
      (ffi:render-view renderer world *test-camera* :outputs '(:depth))
      (let ((depth (ffi:renderer-depth renderer)))
        (is (< (abs (- 1.9d0 (first (pixel depth renderer 24 32)))) 1d-3))
        (is (= 0 (first (pixel depth renderer 0 0))))))))

(test the-rgb-image-shows-the-body-in-its-colour
  (ffi:with-physics-world (world)
    (let ((box (add-box world 7 2 0 0.5d0)))
      (ffi:set-body-color box '(1 0 0 1))
      (ffi:with-renderer (renderer 64 48)
        (ffi:render-view renderer world *test-camera* :outputs '(:rgb :depth :segmentation))
        (let ((rgb (ffi:renderer-rgb renderer)))
          (destructuring-bind (red green blue) (pixel rgb renderer 24 32 3)
            (is (> red 100))
            (is (< green 30))
            (is (< blue 30)))
          (is (not (equal (pixel rgb renderer 24 32 3) (pixel rgb renderer 0 0 3)))))
        (is (equal '(7) (pixel (ffi:renderer-segmentation renderer) renderer 24 32)))))))

(test bodies-out-of-view-or-hidden-are-not-drawn
  (ffi:with-physics-world (world)
    (add-box world 1 2 0 0.5d0)
    (add-box world 2 -2 0 0.5d0)
    (add-box world 3 2 5 0.5d0)
    (let ((hidden (add-box world 4 3 0 0.5d0)))
      (ffi:set-body-visible hidden nil))
    (ffi:with-renderer (renderer 64 48)
      (ffi:render-view renderer world *test-camera* :outputs '(:segmentation))
      (is (= 1 (ffi:renderer-statistics renderer)))
      (ffi:render-view renderer world *test-camera* :outputs '(:segmentation) :only-object-id 2)
      (is (= 0 (ffi:renderer-statistics renderer))))))

(test a-box-behind-a-wall-is-hidden-and-in-front-of-it-seen
  (ffi:with-physics-world (world)
    (let ((wall (ffi:make-rigid-body world (ffi:make-box-shape 0.1d0 2 2) :pose (pose-at 3 0 0.5d0))))
      (ffi:set-body-object-id wall 9))
    (let ((box (add-box world 5 4 0 0.5d0)))
      (ffi:with-renderer (renderer 80 60)
        (multiple-value-bind (visible total occluders)
            (ffi:object-visibility-counts renderer world *test-camera* 5)
          (is (= 0 visible))
          (is (plusp total))
          (is (equal '(9) occluders)))
        (setf (ffi:body-pose box) (pose-at 2 0 0.5d0))
        (multiple-value-bind (visible total occluders)
            (ffi:object-visibility-counts renderer world *test-camera* 5)
          (is (plusp visible))
          (is (= visible total))
          (is (null occluders)))))))

(test an-object-out-of-the-image-still-has-its-size
  (ffi:with-physics-world (world)
    (add-box world 5 0 3 0.5d0)
    (ffi:with-renderer (renderer 80 60)
      (multiple-value-bind (visible total) (ffi:object-visibility-counts renderer world *test-camera* 5)
        (is (= 0 visible))
        (is (plusp total))))))

(test renderers-refuse-empty-images-and-bad-cameras
  (signals ffi:bullet-wrapper-error (ffi:make-renderer 0 10))
  (ffi:with-physics-world (world)
    (ffi:with-renderer (renderer 8 8)
      (signals ffi:bullet-wrapper-error
        (ffi:render-view renderer world (ffi:camera-array (pose-at 0 0 0) 0 0.1d0 10)))
      (ffi:render-view renderer world *test-camera* :outputs '(:segmentation))
      (signals ffi:bullet-wrapper-error (ffi:renderer-rgb renderer)))))
