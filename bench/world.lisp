;;;; Benchmarks of the world layer: physics steps, contact and ray queries against a C++ peer, and visibility renders.

(defpackage #:cram-xform.world.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.world.bench)

;;; Rates are per second of processor time: the machine is shared, and wall
;;; time would count the other programs' work too.  Each figure is the best of
;;; three measurements, ours and the peer's taken by turns, since what else
;;; runs on the machine still moves single measurements by a third.  The
;;; physics loops run on the scene of bullet-wrapper/bench/physics_peer.cpp,
;;; through the ffi layer; the ratio is the peer's rate over ours, the cost of
;;; our binding.

(defparameter *rounds* 3
  "How many times each figure is measured, ours and the peer's by turns.")

(defparameter *seconds-per-measurement* 0.5d0
  "The processor seconds of one measurement.")

(defun processor-rate (thunk &key (operations-per-call 1) (minimum-seconds *seconds-per-measurement*))
  "Operations per processor second of calling THUNK (OPERATIONS-PER-CALL each)
for at least MINIMUM-SECONDS."
  (funcall thunk)
  (loop with start = (get-internal-run-time)
        for calls from 1
        do (funcall thunk)
           (let ((elapsed (/ (- (get-internal-run-time) start) internal-time-units-per-second 1d0)))
             (when (>= elapsed minimum-seconds)
               (return (/ (* calls operations-per-call) elapsed))))))

(defun peer-figures ()
  "The figures one run of the C++ peer prints, as an alist (label . rate), or
NIL when it is not built."
  (let ((program (asdf:system-relative-pathname "cram-xform/world" "build/bench/physics_peer")))
    (when (probe-file program)
      (with-input-from-string (lines (uiop:run-program (list (namestring program)
                                                             (princ-to-string
                                                              *seconds-per-measurement*))
                                                       :output :string))
        (loop for line = (read-line lines nil)
              while line
              for colon = (position #\: line)
              when (and colon (digit-char-p (char (string-left-trim " " (subseq line (1+ colon))) 0)))
                collect (cons (subseq line 0 colon)
                              (let ((*read-default-float-format* 'double-float))
                                (read-from-string line t nil :start (1+ colon)))))))))

(defun best-figures (measure)
  "The best of `*rounds*' calls of MEASURE, each returning an alist (label .
rate) of ours and the peer's figures, taken by turns with a run of the peer:
an alist (label . best rate)."
  (let ((best '()))
    (dotimes (round *rounds* best)
      (dolist (entry (append (funcall measure) (peer-figures)))
        (let ((known (assoc (car entry) best :test #'string=)))
          (if known
              (setf (cdr known) (max (cdr known) (cdr entry)))
              (push (cons (car entry) (cdr entry)) best)))))))

(defun resting-boxes-world ()
  "The peer's scene: a physics world with a ground plane and 100 boxes of 0.2 m
resting on it in a 10 x 10 grid, kept awake; the world and the boxes' handles."
  (let* ((world (cram-xform.ffi:make-physics-world))
         (ground (cram-xform.ffi:make-rigid-body world (cram-xform.ffi:make-plane-shape '(0 0 1) 0)))
         (box (cram-xform.ffi:make-box-shape 0.2d0 0.2d0 0.2d0))
         (boxes (cram-xform.ffi:body-handle-array
                 (loop for i below 100
                       collect (cram-xform.ffi:make-rigid-body
                                world box :kind :dynamic :mass 1
                                          :pose (list (* 0.3d0 (mod i 10)) (* 0.3d0 (floor i 10)) 0.1d0
                                                      0 0 0 1))))))
    (declare (ignore ground))
    (loop for body across boxes
          do (setf (cram-xform.ffi:body-activation body) :always-active))
    (cram-xform.ffi:step-physics-world world 0.01d0 100)
    (values world boxes)))

(defun ratio-figure (label ours peer)
  "Print the peer's rate PEER over OURS under LABEL, against the goal of 1.3."
  (when peer
    (figure label (/ peer ours) "" "at most 1.3")))

(defun measure-physics ()
  "Our physics figures on a fresh scene of 100 resting boxes, as an alist (label
. rate).  The queries come first, on the boxes as they settled; the steps come
last, since how many a measurement takes depends on the machine."
  (multiple-value-bind (world boxes) (resting-boxes-world)
    (unwind-protect
         (let* ((singles (map 'vector (lambda (body) (cram-xform.ffi:body-handle-array (list body)))
                              boxes))
                (flag (make-array 1 :element-type '(signed-byte 32)))
                (flags (make-array 100 :element-type '(signed-byte 32)))
                (rays (cram-xform.ffi:make-double-array 600))
                (bodies (make-array 100 :element-type '(unsigned-byte 64)))
                (hits (cram-xform.ffi:make-double-array 700)))
           (loop for body across boxes
                 for start from 0 by 6
                 for pose = (cram-xform.ffi:body-pose body)
                 do (replace rays (list (aref pose 0) (aref pose 1) 1d0 (aref pose 0) (aref pose 1) -1d0)
                             :start1 start))
           (let ((froms (loop for start from 0 below 600 by 6 collect (subseq rays start (+ start 3))))
                 (tos (loop for start from 0 below 600 by 6 collect (subseq rays (+ start 3) (+ start 6)))))
             (prog1
                 (list (cons "our single contact tests"
                             (processor-rate (lambda ()
                                               (loop for single across singles
                                                     do (cram-xform.ffi:bodies-contact-test single 0 flag)))
                                             :operations-per-call 100))
                       (cons "our batched contact tests"
                             (processor-rate (lambda () (cram-xform.ffi:bodies-contact-test boxes 0 flags))
                                             :operations-per-call 100))
                       (cons "our single ray tests"
                             (processor-rate (lambda ()
                                               (loop for from in froms
                                                     for to in tos
                                                     do (cram-xform.ffi:ray-test world from to)))
                                             :operations-per-call 100))
                       (cons "our batched ray tests"
                             (processor-rate (lambda () (cram-xform.ffi:ray-test-batch world rays bodies hits))
                                             :operations-per-call 100))
                       (cons "our steps"
                             (processor-rate (lambda () (cram-xform.ffi:step-physics-world world 0.01d0 1)))))
               (assert (every #'plusp flags) () "The resting boxes do not touch the ground.")
               (assert (notany #'zerop bodies) () "A ray down onto a box missed it."))))
      (cram-xform.ffi:destroy-physics-world world))))

(define-benchmark physics-against-bullet (:layer :world)
  (let ((figures (best-figures #'measure-physics)))
    (flet ((rate (label) (cdr (assoc label figures :test #'string=))))
      (let ((peer-steps (rate "steps per second"))
            (peer-contacts (rate "contact tests per second"))
            (peer-rays (rate "ray tests per second")))
        (figure "physics steps per second, 100 boxes resting on a plane" (rate "our steps") "1/s")
        (when peer-steps (figure "  the same in C++ against Bullet" peer-steps "1/s"))
        (ratio-figure "  ratio (C++ rate / ours)" (rate "our steps") peer-steps)
        (figure "contact tests of one box per second, one call each"
                (rate "our single contact tests") "1/s")
        (figure "contact tests of one box per second, batched 100 per call"
                (rate "our batched contact tests") "1/s")
        (when peer-contacts (figure "  the same in C++ against Bullet" peer-contacts "1/s"))
        (ratio-figure "  ratio, one call each" (rate "our single contact tests") peer-contacts)
        (ratio-figure "  ratio, batched" (rate "our batched contact tests") peer-contacts)
        (figure "ray tests per second, one call each" (rate "our single ray tests") "1/s")
        (figure "ray tests per second, batched 100 per call" (rate "our batched ray tests") "1/s")
        (when peer-rays (figure "  the same in C++ against Bullet" peer-rays "1/s"))
        (ratio-figure "  ratio, one call each" (rate "our single ray tests") peer-rays)
        (ratio-figure "  ratio, batched" (rate "our batched ray tests") peer-rays)))))

;;; Rendering: one visibility computation (the renders behind it) of a cup on
;;; the sink counter from about where the PR2's head camera is, in the kitchen
;;; with the PR2 in it, at 320 x 240.

(defun project-file (name)
  "The absolute pathname of the project file NAME."
  (asdf:system-relative-pathname "cram-xform/world" name))

(defun kitchen-scene ()
  "A new world with the kitchen, the PR2 in front of the sink counter and a cup on it."
  (let ((world (btr:make-world)))
    (btr:add-object world :static-plane :floor nil)
    (btr:add-object world :urdf :kitchen nil :urdf (project-file "urdf/kitchen.urdf"))
    (btr:add-object world :urdf :pr2 (cl-tf:make-pose (cl-tf:make-3d-vector 0.7d0 0.29d0 0)
                                                      (cl-tf:make-identity-rotation))
                    :urdf (project-file "urdf/pr2.urdf"))
    (btr:add-object world :mesh :cup (cl-tf:make-pose (cl-tf:make-3d-vector 1.35d0 0.4d0 0.86d0)
                                                      (cl-tf:make-identity-rotation))
                    :mesh (project-file "meshes/cup.stl") :mass 0.1)
    world))

(define-benchmark visibility-render (:layer :world)
  (let* ((world (kitchen-scene))
         (camera (make-instance 'btr:camera
                                :pose (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 0.29d0 1.45d0)
                                                       (cl-tf:axis-angle->quaternion
                                                        (cl-tf:make-3d-vector 0 1 0) 0.6d0))
                                :width 320 :height 240)))
    (unwind-protect
         (let ((visibility (btr:calculate-object-visibility world camera :cup)))
           (assert (plusp (btr:object-visibility-percentage visibility)) ()
                   "The benchmark's camera does not see its cup.")
           (multiple-value-bind (bodies triangles)
               (cram-xform.ffi:renderer-statistics (btr::world-renderer world 320 240))
             (figure "visibility of a cup in the kitchen, 320 x 240: bodies drawn" bodies "")
             (figure "  triangles drawn (all its renders)" triangles ""))
           (figure "  visibility computations per second of wall time"
                   (operations-per-second
                    (lambda () (btr:calculate-object-visibility world camera :cup))
                    :minimum-seconds 2d0)
                   "1/s")
           (figure "  visibility computations per processor second (all threads)"
                   (processor-rate (lambda () (btr:calculate-object-visibility world camera :cup))
                                   :minimum-seconds 2d0)
                   "1/s"))
      (btr:destroy-world world))))

;;; What projection does most: moving the robot's joints, checking its
;;; collisions, and putting the world back at the start of a run.

(define-benchmark world-operations (:layer :world)
  (let* ((world (kitchen-scene))
         (pr2 (btr:object world :pr2))
         (state (btr:world-state world))
         (torso 0))
    (unwind-protect
         (progn
           (figure "PR2 joint updates per second (FK, every link body moved)"
                   (processor-rate (lambda ()
                                     (setf torso (- 0.1d0 torso))
                                     (btr:set-robot-state-from-joints
                                      (list (cons "torso_lift_joint" torso)) pr2)))
                   "1/s")
           (figure "PR2-versus-kitchen collision checks per second"
                   (processor-rate (lambda () (btr:robot-collisions pr2 :world world)))
                   "1/s")
           (figure "world states taken per second (kitchen, PR2, cup)"
                   (processor-rate (lambda () (btr:world-state world)))
                   "1/s")
           (figure "world states restored per second"
                   (processor-rate (lambda () (btr:restore-world-state state)))
                   "1/s"))
      (btr:destroy-world world))))
