;;;; Benchmarks of the designators layer: location designator solutions per second, on surfaces and for base poses.

(defpackage #:cram-xform.designators.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.designators.bench)

;;; Rates are per second of processor time: the machine is shared, and wall
;;; time would count the other programs' work too.  The scene is the
;;; thesis': the kitchen, the PR2 at the corridor's centre with its arms
;;; parked, three objects on the sink counter.

(defun processor-seconds-of (thunk)
  "The processor seconds one call of THUNK takes."
  (let ((start (get-internal-run-time)))
    (funcall thunk)
    (/ (- (get-internal-run-time) start) internal-time-units-per-second 1d0)))

(defun call-with-scene (function)
  "Call FUNCTION in a new current world with the kitchen, the PR2 and three
objects on the sink counter, the random state seeded."
  (btr:with-new-world (world)
    (cram-xform.robot:spawn-kitchen)
    (cram-xform.robot:spawn-pr2 :pose (cl-tf:make-pose (cl-tf:make-3d-vector 0.3d0 0.3d0 0d0)
                                                       (cl-tf:make-identity-rotation)))
    (loop for (name type x y) in '((:cup-1 :cup 1.45d0 0.0d0) (:milk-1 :milk 1.55d0 0.4d0)
                                   (:cereal-1 :breakfast-cereal 1.6d0 0.8d0))
          do (cram-xform.robot:spawn-object name type
                                            (cram-xform.robot:standing-pose type 0.85d0 x y)))
    (let ((*random-state* (sb-ext:seed-random-state 1)))
      (funcall function))))

(defun solutions-per-second (make-designator count)
  "Solutions per processor second of the designators MAKE-DESIGNATOR makes:
COUNT solutions of one designator through next-solution, its resolution
included, repeated for at least a second.  Also the seconds of the first
solution (the resolution: costmap, surfaces), as a second value."
  (let ((first-seconds '())
        (solutions 0)
        (seconds 0d0))
    (loop while (< seconds 1d0)
          do (let ((designator (funcall make-designator)))
               (push (processor-seconds-of (lambda () (desig:reference designator))) first-seconds)
               (incf seconds (first first-seconds))
               (incf seconds (processor-seconds-of
                              (lambda ()
                                (loop repeat (1- count)
                                      for current = (desig:next-solution designator)
                                        then (desig:next-solution current)
                                      while current))))
               (incf solutions count)))
    (values (/ solutions seconds)
            (/ (reduce #'+ first-seconds) (length first-seconds)))))

(defun rejected-share (make-designator validator count)
  "The share of the first COUNT candidates of MAKE-DESIGNATOR's designator
that VALIDATOR (a validator's name) rejects."
  (let* ((desig:*disabled-location-validators* (list validator))
         (designator (funcall make-designator))
         (poses (cut:force-ll (cut:lazy-take count (desig:designator-solutions designator)))))
    (let ((desig:*disabled-location-validators* '()))
      (/ (count :reject poses :key (lambda (pose) (funcall validator designator pose)))
         (float (length poses) 1d0)))))

(defun sink-counter ()
  "A location on the sink counter."
  (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top")))

(defun sink-counter-for-milk ()
  "A location on the sink counter for the milk."
  (let ((?milk (desig:an object (type milk) (name milk-1))))
    (desig:a location (on "CounterTop") (name "iai_kitchen_sink_area_counter_top") (for ?milk))))

(defun reachable-cup ()
  "A base pose to reach the cup on the sink counter."
  (let ((?cup (desig:an object (type cup) (name cup-1))))
    (desig:a location (reachable-for pr2) (object ?cup))))

(defun visible-counter ()
  "A base pose to see the middle of the sink counter."
  (let ((?pose (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector 1.5d0 0.3d0 0.9d0)
                                        (cl-tf:make-identity-rotation))))
    (desig:a location (visible-for pr2) (location (desig:a location (pose ?pose))))))

(defun validators-of-other-layers ()
  "The location validators in use that layers above this one registered (the
robot layer's reachability and visibility checks)."
  (remove (find-package '#:cram-xform.designators) (desig:location-validators)
          :key #'symbol-package))

(define-benchmark location-designator-solutions (:layer :designators)
  (format t "~&  The designators layer's own resolution.  Disabled here, the validators
  of other layers: ~{~(~a~)~^, ~}.
  Base poses are checked for the PR2's collisions only, placements for the
  objects on the counter; the robot layer's benchmark measures its validators.~%"
          (validators-of-other-layers))
  (call-with-scene
   (lambda ()
     (let ((desig:*disabled-location-validators* (validators-of-other-layers)))
     (flet ((report (label make-designator count)
              (multiple-value-bind (rate first) (solutions-per-second make-designator count)
                (figure (format nil "~a: solutions" label) rate "/s")
                (figure (format nil "~a: first" label) (* 1000 first) "ms"))))
       (report "on the sink counter" #'sink-counter 50)
       (report "on the sink counter (for milk)" #'sink-counter-for-milk 50)
       (report "reachable-for the cup" #'reachable-cup 20)
       (report "visible-for the counter" #'visible-counter 20)
       (let ((desig:*disabled-location-validators* (cons 'desig:base-collision-validator
                                                          desig:*disabled-location-validators*)))
         (report "reachable-for, no collision check" #'reachable-cup 20))
       (figure "reachable-for candidates in collision"
               (* 100 (rejected-share #'reachable-cup 'desig:base-collision-validator 200)) "%")
       (figure "visible-for candidates in collision"
               (* 100 (rejected-share #'visible-counter 'desig:base-collision-validator 200)) "%")
       (let ((designator (reachable-cup)))
         (desig:reference designator)
         (figure "one base collision check"
                 (* 1000 (/ (processor-seconds-of
                             (lambda ()
                               (loop repeat 200
                                     do (desig:base-collision-validator
                                         designator (desig:reference designator)))))
                            200))
                 "ms")))))))
