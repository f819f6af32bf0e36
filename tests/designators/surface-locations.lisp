;;;; Tests of placement locations on surfaces: on the counter's top, clear of other objects, lazy and reproducible.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun sink-counter-location ()
  "The thesis' location on the sink counter."
  (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top")))

(defun first-solutions (designator count)
  "The poses of DESIGNATOR's first COUNT solutions (fewer when it has fewer)."
  (cut:force-ll (cut:lazy-take count (desig:designator-solutions designator))))

(defun on-sink-counter-p (pose &key (margin 0d0))
  "True when POSE's origin lies on the sink counter's top (x 1.2475 to 1.8225,
y -0.51 to 1.09), MARGIN inside its edges."
  (let ((origin (cl-tf:origin pose)))
    (and (<= (+ 1.2475d0 margin) (cl-tf:x origin) (- 1.8225d0 margin))
         (<= (+ -0.51d0 margin) (cl-tf:y origin) (- 1.09d0 margin)))))

(defun clear-of-p (pose object radius)
  "True when the disc of RADIUS around POSE's origin keeps clear of OBJECT's extent."
  (destructuring-bind (min-x min-y min-z max-x max-y max-z) (desig:object-extent object)
    (declare (ignore min-z max-z))
    (let* ((origin (cl-tf:origin pose))
           (dx (max 0 (- min-x (cl-tf:x origin)) (- (cl-tf:x origin) max-x)))
           (dy (max 0 (- min-y (cl-tf:y origin)) (- (cl-tf:y origin) max-y))))
      (>= (+ (* dx dx) (* dy dy)) (* radius radius)))))

(test a-location-on-the-sink-counter-is-on-its-surface-and-clear-of-other-objects
  (with-kitchen-world (world)
    (add-box world :milk-1 1.5 0.3 0.95)
    (add-box world :cereal-1 1.6 -0.2 1.0 :size '(0.1 0.2 0.3))
    (let ((poses (first-solutions (sink-counter-location) 60)))
      (is (= 60 (length poses)))
      (dolist (pose poses)
        (is (< (abs (- 0.85d0 (cl-tf:z (cl-tf:origin pose)))) 1d-9))
        (is (on-sink-counter-p pose))
        (is (clear-of-p pose (btr:object world :milk-1) desig:*default-placement-radius*))
        (is (clear-of-p pose (btr:object world :cereal-1) desig:*default-placement-radius*))))))

(test a-location-for-an-object-leaves-room-for-it-and-lifts-it-onto-the-surface
  (with-kitchen-world (world)
    (add-box world :milk-1 1.5 0.3 0.95)
    (add-box world :cup-1 0 0 0.5 :size '(0.1 0.1 0.2))
    (let* ((?object (desig:an object (type cup) (name cup-1)))
           (poses (first-solutions (desig:a location (on "CounterTop")
                                            (name "iai_kitchen_sink_area_counter_top")
                                            (for ?object))
                                   40))
           (radius (sqrt (* 2 (expt 0.05 2)))))
      (is (= 40 (length poses)))
      (dolist (pose poses)
        (is (< (abs (- 0.95d0 (cl-tf:z (cl-tf:origin pose)))) 0.01d0))
        (is (on-sink-counter-p pose :margin (- radius 0.01d0)))
        (is (clear-of-p pose (btr:object world :milk-1) (- radius 0.01d0)))))))

(test next-solution-gives-different-placements-and-stays-lazy
  (with-kitchen-world (world)
    (let* ((location (sink-counter-location))
           (chain (loop repeat 100
                        for current = location then (desig:next-solution current)
                        collect current))
           (poses (mapcar #'desig:reference chain)))
      (is (= 100 (length (remove-duplicates poses :test #'cl-tf:pose=))))
      (is (eq (car (last chain)) (desig:current-desig location)))
      (is (not (null (cdr (desig:location-solutions (car (last chain))))))))))

(test a-full-counter-runs-out-of-placements
  (with-kitchen-world (world)
    (add-box world :board 1.535 0.29 0.9 :size '(0.6 1.7 0.1))
    (signals desig:designator-error (desig:reference (sink-counter-location)))))

(test a-counter-top-without-a-name-is-any-counter-top
  (with-kitchen-world (world)
    (let ((poses (first-solutions (desig:a location (on "CounterTop")) 80)))
      (is (some #'on-sink-counter-p poses))
      (is (some (lambda (pose) (< (cl-tf:x (cl-tf:origin pose)) -0.6d0)) poses))
      (is (every (lambda (pose) (or (< (abs (- 0.85d0 (cl-tf:z (cl-tf:origin pose)))) 1d-9)
                                    (< (abs (- 0.861d0 (cl-tf:z (cl-tf:origin pose)))) 1d-9)))
                 poses)))))

(test an-unknown-surface-is-a-designator-error-naming-it
  (with-kitchen-world (world)
    (handler-case (progn (desig:reference (desig:a location (on "CounterTop") (name "no_such_top")))
                         (fail "A missing surface was resolved."))
      (desig:designator-error (error)
        (is (search "no_such_top" (princ-to-string error)))))
    (signals desig:designator-error (desig:reference (desig:a location (on "Shelf"))))))

(test the-same-seed-gives-the-same-placements
  (with-kitchen-world (world)
    (flet ((placements (seed)
             (let ((*random-state* (sb-ext:seed-random-state seed)))
               (mapcar #'cl-tf:pose->list (first-solutions (sink-counter-location) 10)))))
      (is (equal (placements 42) (placements 42)))
      (is (not (equal (placements 42) (placements 43)))))))
