;;;; Benchmarks of the projected robot: base pose solutions with the reachable-for and visible-for validators, perception, and each motion.

(defpackage #:cram-xform.robot.projection.bench
  (:use #:cl #:cram-xform.bench)
  (:local-nicknames (#:robot #:cram-xform.robot)))

(in-package #:cram-xform.robot.projection.bench)

;;; The scene: the kitchen, the PR2 in the corridor and a cup on the sink
;;; counter, as a fetch finds them.  Rates are per second of processor time
;;; (the machine is shared), each the best of three measurements.  The
;;; motions run outside a top-level plan, so that the figures do not include
;;; recording thousands of task tree nodes.

(defparameter *rounds* 3
  "How many times each figure is measured; the best is printed.")

(defun processor-rate (thunk &key (operations-per-call 1) (minimum-seconds 0.5d0))
  "Operations per processor second of calling THUNK (OPERATIONS-PER-CALL each)
for at least MINIMUM-SECONDS, the best of `*rounds*'."
  (funcall thunk)
  (loop repeat *rounds*
        maximize (loop with start = (get-internal-run-time)
                       for calls from 1
                       do (funcall thunk)
                          (let ((elapsed (/ (- (get-internal-run-time) start)
                                            internal-time-units-per-second 1d0)))
                            (when (>= elapsed minimum-seconds)
                              (return (/ (* calls operations-per-call) elapsed)))))))

(defun base-pose (x y &optional (yaw 0d0))
  "The base pose at X Y on the floor, turned by YAW."
  (cl-tf:make-pose (cl-tf:make-3d-vector x y 0d0)
                   (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) yaw)))

(defun call-with-scene (function)
  "Call FUNCTION with the cup in a new current world holding the kitchen, the
PR2 at 0 0.5 and a cup on the sink counter, the projected robot running."
  (btr:with-new-world (world)
    (robot:spawn-kitchen)
    (robot:spawn-pr2 :pose (base-pose 0d0 0.5d0))
    (let ((cup (robot:spawn-object :cup :cup (robot:standing-pose
                                              :cup (robot:surface-top-height robot:*sink-counter-top*)
                                              1.4d0 0.45d0)))
          (*random-state* (sb-ext:seed-random-state 1)))
      (robot:with-projected-robot
        (funcall function cup)))))

(defun solutions (designator count)
  "Walk COUNT solutions of the location DESIGNATOR (or as many as it has)."
  (loop for current = designator then (desig:next-solution current)
        repeat count
        while current
        do (desig:reference current)))

(defun location-rate (make-designator &optional disabled)
  "Solutions per processor second of the location designators MAKE-DESIGNATOR
makes, 10 solutions each, with the validators DISABLED switched off."
  (let ((desig:*disabled-location-validators* disabled))
    (processor-rate (lambda () (solutions (funcall make-designator) 10)) :operations-per-call 10)))

(define-benchmark base-pose-locations (:layer :robot)
  (call-with-scene
   (lambda (cup)
     (declare (ignore cup))
     (let ((?cup (desig:an object (type cup) (name cup)))
           (?place (robot:standing-pose :cup 0.85d0 1.4d0 0.2d0)))
       (flet ((reachable () (desig:a location (reachable-for pr2) (object ?cup)))
              (visible () (desig:a location (visible-for pr2) (object ?cup)))
              (visible-place () (desig:a location (visible-for pr2)
                                  (location (desig:a location (pose ?place))))))
         (figure "reachable-for a cup: solutions per second" (location-rate #'reachable) "1/s")
         (figure "  the same without the IK validator"
                 (location-rate #'reachable '(robot:reachable-for-validator)) "1/s")
         (figure "visible-for a cup: solutions per second" (location-rate #'visible) "1/s")
         (figure "  the same without the rendering validator"
                 (location-rate #'visible '(robot:visible-for-validator)) "1/s")
         (figure "visible-for a location on the counter: solutions per second"
                 (location-rate #'visible-place) "1/s"))))))

(define-benchmark perception (:layer :robot)
  (call-with-scene
   (lambda (cup)
     (let ((robot robot:*projected-robot*)
           (?pose (base-pose 0.75d0 0.6d0))
           (?cup-pose (btr:pose cup)))
       (progn
         (exe:perform (desig:a motion (type going) (pose ?pose)))
         (exe:perform (desig:a motion (type looking) (pose ?cup-pose)))
         (let ((camera (robot:perception-camera robot))
               (world (btr:world robot)))
           (btr:calculate-object-visibility world camera cup)
           (multiple-value-bind (bodies triangles)
               (cram-xform.ffi:renderer-statistics
                (btr::world-renderer world robot:*perception-image-width* robot:*perception-image-height*))
             (figure (format nil "one perception render pair, ~d x ~d: bodies drawn"
                             robot:*perception-image-width* robot:*perception-image-height*)
                     bodies "")
             (figure "  triangles drawn (both renders)" triangles ""))
           (figure "  visibility of the cup (render + counting): ms each"
                   (/ 1000 (processor-rate (lambda () (btr:calculate-object-visibility world camera cup))))
                   "ms")
           (figure "  a detecting motion of a cup in view: ms each"
                   (/ 1000 (processor-rate
                            (lambda ()
                              (exe:perform (desig:a motion (type detecting)
                                                    (object (desig:an object (type cup))))))))
                   "ms")
           (figure "  a detecting motion of milk (none there): ms each"
                   (/ 1000 (processor-rate
                            (lambda ()
                              (handler-case (exe:perform (desig:a motion (type detecting)
                                                                  (object (desig:an object (type milk)))))
                                (common-fail:object-not-found () nil)))))
                   "ms")))))))

(defun milliseconds-and-failures (thunk)
  "The processor milliseconds per call of THUNK and the share of its calls
that ended in a plan failure, as two values."
  (let ((calls 0) (failures 0))
    (values (/ 1000 (processor-rate (lambda ()
                                      (incf calls)
                                      (handler-case (funcall thunk)
                                        (cpl:plan-failure () (incf failures))))))
            (/ failures calls 1d0))))

(defun motion-figure (label thunk)
  "Print the milliseconds per call of THUNK, performing motions, under LABEL,
and how often it failed."
  (multiple-value-bind (milliseconds failures) (milliseconds-and-failures thunk)
    (figure label milliseconds "ms")
    (figure "  calls that failed" (* 100 failures) "%")))

(define-benchmark motions (:layer :robot)
  (call-with-scene
   (lambda (cup)
     (let* ((?near (base-pose 0.75d0 0.6d0))
            (?far (base-pose 0.7d0 0.3d0))
            (?cup-pose (btr:pose cup))
            (grasp-poses (robot:grasp-poses :cup :front ?cup-pose))
            (?pre-grasp (first grasp-poses))
            (?grasp (second grasp-poses)))
       (motion-figure "going twice (each with its collision check): ms"
                      (lambda ()
                        (exe:perform (desig:a motion (type going) (pose ?near)))
                        (exe:perform (desig:a motion (type going) (pose ?far)))))
       (exe:perform (desig:a motion (type going) (pose ?near)))
       (motion-figure "looking: ms"
                      (lambda () (exe:perform (desig:a motion (type looking) (pose ?cup-pose)))))
       (motion-figure "moving-tcp to the pre-grasp, then parking: ms"
                      (lambda ()
                        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?pre-grasp)))
                        (exe:perform (desig:a motion (type moving-arm-joints) (right-joint-states :park)))))
       (exe:perform (desig:a motion (type moving-tcp) (right-pose ?pre-grasp)))
       (motion-figure "moving-tcp to the grasp and back to the pre-grasp: ms"
                      (lambda ()
                        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?grasp)
                                              (collision-mode allow-hand)))
                        (exe:perform (desig:a motion (type moving-tcp) (right-pose ?pre-grasp)))))
       (exe:perform (desig:a motion (type moving-tcp) (right-pose ?grasp) (collision-mode allow-hand)))
       (motion-figure "gripping the cup, letting go (stability check): ms"
                      (lambda ()
                        (exe:perform (desig:a motion (type gripping) (gripper right)))
                        (exe:perform (desig:a motion (type opening-gripper) (gripper right)))))))))
