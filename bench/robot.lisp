;;;; Benchmarks of the robot layer: IK of the PR2's arms and forward kinematics of the whole PR2.

(defpackage #:cram-xform.robot.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.robot.bench)

;;; Rates are per second of processor time: the machine is shared, and wall
;;; time would count the other programs' work too.

(defun processor-seconds-of (thunk)
  "The processor seconds one call of THUNK takes."
  (let ((start (get-internal-run-time)))
    (funcall thunk)
    (/ (- (get-internal-run-time) start) internal-time-units-per-second 1d0)))

(defun random-chain-configuration (chain)
  "Random positions within the limits for CHAIN's variables (continuous joints in -pi..pi)."
  (let ((model (cram-xform.ffi:kinematic-chain-model chain)))
    (map 'cram-xform.ffi:double-vector
         (lambda (variable)
           (let ((lower (aref (cram-xform.ffi:kinematic-model-lower-limits model) variable))
                 (upper (aref (cram-xform.ffi:kinematic-model-upper-limits model) variable)))
             (if (= 1 (sbit (cram-xform.ffi:kinematic-model-continuous model) variable))
                 (- (random (* 2 pi)) pi)
                 (+ lower (random (- upper lower))))))
         (cram-xform.ffi:kinematic-chain-variables chain))))

(defun middle-configuration (chain)
  "The middle of each of CHAIN's joint ranges (0 for continuous joints)."
  (let ((model (cram-xform.ffi:kinematic-chain-model chain)))
    (map 'cram-xform.ffi:double-vector
         (lambda (variable)
           (if (= 1 (sbit (cram-xform.ffi:kinematic-model-continuous model) variable))
               0d0
               (* 0.5d0 (+ (aref (cram-xform.ffi:kinematic-model-lower-limits model) variable)
                           (aref (cram-xform.ffi:kinematic-model-upper-limits model) variable)))))
         (cram-xform.ffi:kinematic-chain-variables chain))))

(defun reachable-goals (chain count)
  "COUNT tool poses of CHAIN (7 doubles each, end to end) from random configurations."
  (let ((goals (make-array (* 7 count) :element-type 'double-float)))
    (dotimes (i count goals)
      (replace goals (cram-xform.ffi:chain-tip-pose chain (random-chain-configuration chain))
               :start1 (* 7 i)))))

(defun peer-figure (program label)
  "The figure labelled LABEL that the C++ peer PROGRAM prints, or NIL when it is not built."
  (when (probe-file program)
    (let ((output (uiop:run-program (list (namestring program)
                                          (namestring (asdf:system-relative-pathname
                                                       "cram-xform/robot" "urdf/pr2.urdf"))
                                          "20000")
                                    :output :string)))
      (with-input-from-string (lines output)
        (loop for line = (read-line lines nil)
              while line
              when (search label line)
                do (return (let ((*read-default-float-format* 'double-float))
                             (read-from-string (subseq line (length label))))))))))

(define-benchmark arm-inverse-kinematics (:layer :robot)
  (let* ((*random-state* (sb-ext:seed-random-state 42))
         (chain (cram-xform.robot:arm-chain :right))
         (count 20000)
         (goals (reachable-goals chain count))
         (seed (middle-configuration chain))
         (seeds (make-array (* 7 count) :element-type 'double-float)))
    (dotimes (i count) (replace seeds seed :start1 (* 7 i)))
    (let (outcomes iterations)
      (let ((seconds (processor-seconds-of
                      (lambda ()
                        (multiple-value-bind (positions solved steps)
                            (cram-xform.ffi:solve-chain-ik-batch chain goals seeds count
                                                                 :random-seed 7)
                          (declare (ignore positions))
                          (setf outcomes solved iterations steps))))))
        (figure "IK solves per second, batched (random reachable goals)" (/ count seconds) "1/s"
                "20,000; target 80,000")
        (figure "IK success rate" (* 100d0 (/ (count :solved outcomes) count)) "%" "99.98")
        (figure "IK mean iterations per solve"
                (/ (reduce #'+ iterations) (float count 1d0)) "")))
    (let* ((calls 5000)
           (solved 0)
           (seconds (processor-seconds-of
                     (lambda ()
                       (dotimes (i calls)
                         (when (eq :solved
                                   (nth-value 1 (cram-xform.ffi:solve-chain-ik
                                                 chain (subseq goals (* 7 i) (* 7 (1+ i))) seed
                                                 :random-seed i)))
                           (incf solved)))))))
      (figure "IK solves per second, one call each" (/ calls seconds) "1/s")
      (figure "  success rate of those" (* 100d0 (/ solved calls)) "%"))
    (let* ((robot (cram-xform.robot:make-robot-state))
           (calls 2000)
           (map-goals (loop repeat calls
                            collect (cram-xform.robot:tool-frame-pose
                                     robot :right
                                     :joint-positions (mapcar #'cons
                                                              (cram-xform.robot:arm-joint-names :right)
                                                              (coerce (random-chain-configuration chain)
                                                                      'list)))))
           (solved 0)
           (seconds (processor-seconds-of
                     (lambda ()
                       (dolist (goal map-goals)
                         (when (cram-xform.robot:ik robot :right goal) (incf solved)))))))
      (figure "robot-level (ik robot arm pose) per second, map frame" (/ calls seconds) "1/s")
      (figure "  success rate of those" (* 100d0 (/ solved calls)) "%"))
    (let ((peer (peer-figure (asdf:system-relative-pathname "cram-xform/robot"
                                                            "build/bench/kinematics")
                             "ik solves per second")))
      (when peer
        (figure "the same batch in C++ (build/bench/kinematics)" peer "1/s")))))

(define-benchmark whole-robot-forward-kinematics (:layer :robot)
  (let* ((model (cram-xform.robot:pr2-kinematic-model))
         (positions (cram-xform.robot:robot-joint-positions (cram-xform.robot:make-robot-state)))
         (result (make-array (* 7 (cram-xform.ffi:kinematic-model-link-count model))
                             :element-type 'double-float))
         (calls 50000)
         (seconds (processor-seconds-of
                   (lambda ()
                     (dotimes (i calls)
                       (cram-xform.ffi:compute-link-poses model positions result))))))
    (figure (format nil "FK of all ~d PR2 links per second" (cram-xform.ffi:kinematic-model-link-count model))
            (/ calls seconds) "1/s")
    (let* ((batch 1000)
           (batch-positions (make-array (* batch (length positions)) :element-type 'double-float))
           (batch-result (make-array (* batch (length result)) :element-type 'double-float)))
      (dotimes (i batch) (replace batch-positions positions :start1 (* i (length positions))))
      (let ((seconds (processor-seconds-of
                      (lambda ()
                        (dotimes (i 20)
                          (cram-xform.ffi:compute-link-poses-batch model batch-positions batch
                                                                   batch-result))))))
        (figure "FK of the whole PR2 per second, batched" (/ (* 20 batch) seconds) "1/s")))))
