;;;; Tests of src/world/simulation.lisp: dropped boxes come to rest; stacks stand and overhangs fall.

(in-package #:cram-xform.world.tests)

(def-suite simulation :in world
  :description "Simulating physics and stability.")

(in-suite simulation)

(test a-box-dropped-on-a-plane-comes-to-rest-at-its-half-height
  (btr:with-new-world (world)
    (add-floor world)
    (let ((box (btr:add-object world :box :box (at 0 0 0.5) :size '(0.3 0.3 0.2) :mass 2)))
      (btr:simulate world 2)
      (is (near-p 0.1 (z-of box) 2d-3))
      (is (btr:stable-p world box)))))

(test a-stack-is-stable
  (btr:with-new-world (world)
    (add-floor world)
    (let ((boxes (loop for i below 3
                       collect (btr:add-object world :box (intern (format nil "S~d" i) :keyword)
                                               (at 0 0 (+ 0.1 (* 0.2 i))) :size '(0.2 0.2 0.2)
                                                                          :mass 1))))
      (is (btr:stable-p world boxes :seconds 1)))))

(test a-box-over-an-edge-is-not-stable
  (btr:with-new-world (world)
    (add-floor world)
    (btr:add-object world :box :table (at 0 0 0.4) :size '(0.6 0.6 0.8))
    ;; Two thirds of the box hang over the table's edge at x = 0.3.
    (let ((box (btr:add-object world :box :box (at 0.4 0 0.9) :size '(0.3 0.1 0.2) :mass 1)))
      (is (not (btr:stable-p world box :seconds 1)))
      (is (near-p 0.9 (z-of box) 1d-9)))))

(test stable-p-leaves-the-world-as-it-was
  (btr:with-new-world (world)
    (add-floor world)
    (let* ((box (btr:add-object world :box :box (at 0 0 1) :size '(0.2 0.2 0.2) :mass 1))
           (pose (btr:pose box)))
      (is (not (btr:stable-p world :box)))
      (is (equalp pose (btr:pose box))))))
