;;;; Tests of src/world/rendering.lisp: camera images of a world and PNGs of camera views.

(in-package #:cram-xform.world.tests)

(def-suite rendering :in world
  :description "Rendering camera views.")

(in-suite rendering)

(defun small-camera (pose)
  "A camera of 80 x 60 pixels at POSE."
  (make-instance 'btr:camera :pose pose :width 80 :height 60 :fov-y 0.8d0))

(test a-camera-image-shows-the-objects-in-view
  (btr:with-new-world (world)
    (let ((box (btr:add-object world :box :box (at 2 0 1) :size '(0.4 0.4 0.4) :color '(0 0 1 1)))
          (image (progn (btr:add-object world :box :behind (at -2 0 1))
                        (btr:render-camera-view world (small-camera (at 0 0 1))))))
      (is (= 80 (btr:camera-image-width image)))
      (is (= (* 3 80 60) (length (btr:camera-image-rgb image))))
      (let ((centre (+ 40 (* 30 80))))
        (is (= (btr:object-id box) (aref (btr:camera-image-segmentation image) centre)))
        (is (near-p 1.8 (aref (btr:camera-image-depth image) centre) 1d-3))
        (is (> (aref (btr:camera-image-rgb image) (+ 2 (* 3 centre)))
               (aref (btr:camera-image-rgb image) (* 3 centre)))))
      (is (not (find (btr:object-id (btr:object world :behind))
                     (btr:camera-image-segmentation image)))))))

(test a-camera-view-is-saved-as-a-png-of-its-size
  (btr:with-new-world (world)
    (btr:add-object world :box :box (at 2 0 1))
    (cram-xform.tests:with-temporary-directory (directory)
      (let ((file (btr:save-camera-view-png world (small-camera (at 0 0 1))
                                            (merge-pathnames "view.png" directory))))
        (is (equal '(80 60) (multiple-value-list (btr:png-size file))))))))
