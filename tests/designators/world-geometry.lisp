;;;; Tests of the world as location reasoning sees it: surfaces, floor obstacles and objects' extents.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(test surfaces-are-the-tops-of-their-links-collision-boxes
  (with-kitchen-world (world)
    (let ((sink (desig:find-surface "iai_kitchen_sink_area_counter_top"))
          (island (desig:find-surface "kitchen_island_surface")))
      (is (< (abs (- 0.85d0 (desig:surface-top-z sink))) 1d-9))
      (is (< (abs (- 0.861d0 (desig:surface-top-z island))) 1d-9))
      (is (string= "iai_kitchen_sink_area_counter_top" (desig:surface-link sink)))
      (is (eq :kitchen (btr:name (desig:surface-object sink)))))))

(test a-surface-link-that-is-missing-or-has-no-box-is-a-designator-error
  (with-kitchen-world (world)
    (signals desig:designator-error (desig:find-surface "no_such_counter"))
    (signals desig:designator-error (desig:find-surface "sink_area_sink"))))

(test floor-obstacles-leave-out-the-floor-and-the-robot
  (with-kitchen-world (world :robot t)
    (let ((extents (desig:floor-obstacle-extents)))
      (is (plusp (length extents)))
      (is (every (lambda (extent) (> (sixth extent) desig:*floor-clearance*)) extents))
      ;; The robot stands at the origin, in the free corridor.
      (is (notany (lambda (extent)
                    (destructuring-bind (min-x min-y min-z max-x max-y max-z) extent
                      (declare (ignore min-z max-z))
                      (and (<= min-x 0 max-x) (<= min-y 0 max-y))))
                  extents))
      ;; The sink counter's cabinet is one of them.
      (is (some (lambda (extent) (and (< (abs (- (first extent) 1.2675d0)) 1d-3)
                                      (< (abs (- (fourth extent) 1.8225d0)) 1d-3)))
                extents)))))

(test an-object-s-extent-is-its-bounding-box
  (with-kitchen-world (world)
    (add-box world :box-1 0.5 0.5 1 :size '(0.2 0.4 0.6))
    (let ((extent (desig:object-extent (btr:object world :box-1))))
      (is (< (abs (- 0.4d0 (first extent))) 0.01d0))
      (is (< (abs (- 0.3d0 (second extent))) 0.01d0))
      (is (< (abs (- 0.7d0 (third extent))) 0.01d0))
      (is (< (abs (- 1.3d0 (sixth extent))) 0.01d0)))))

(test location-reasoning-without-a-world-is-a-designator-error
  (let ((btr:*current-bullet-world* nil))
    (signals desig:designator-error (desig:find-surface "iai_kitchen_sink_area_counter_top"))))
