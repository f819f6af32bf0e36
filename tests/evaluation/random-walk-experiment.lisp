;;;; An experiment that needs no robot, for the runner's tests: random walks whose lengths are the metrics.

(in-package #:cram-xform.evaluation.tests)

(defvar *step-scale* nil
  "How long a step of the transformed walker is, relative to the original's;
drawn by the experiment's setup, so that every process must draw the same.")

(defun walk-length (steps step-scale)
  "The length of a planar random walk of STEPS steps of random lengths in [0,
STEP-SCALE), and its distance from the start, drawn from `*random-state*'."
  (let ((x 0d0) (y 0d0) (length 0d0))
    (declare (type double-float x y length step-scale) (type fixnum steps))
    (dotimes (step steps)
      (let ((step-length (* step-scale (random 1d0)))
            (angle (random (* 2 pi))))
        (incf length step-length)
        (incf x (* step-length (cos angle)))
        (incf y (* step-length (sin angle)))))
    (values length (sqrt (+ (* x x) (* y y))))))

(defun random-walk-sample (variant seed steps)
  "The metrics of one sample: the robot walks (navigation) and its gripper
wanders (gripper distance); the transformed variant's base takes shorter
steps.  A walk that strays far counts as an error."
  (declare (ignore seed))
  (let ((scale (if (string= variant "original") 1d0 *step-scale*))
        (step-count (+ steps (random steps))))
    (multiple-value-bind (navigation-distance straying) (walk-length step-count scale)
      (let ((gripper-distance (walk-length (floor step-count 4) 0.3d0)))
        (list :navigation-distance navigation-distance
              :gripper-distance gripper-distance
              :total-distance (+ navigation-distance gripper-distance)
              :actions step-count
              :error (> straying (* 1.8d0 (sqrt (float step-count 1d0)) scale 0.58d0))
              :duration (/ navigation-distance 0.5d0)
              :container-work 0)))))

(cram-xform.evaluation:define-experiment random-walk-experiment
    (&key (samples 3) (first-seed 1) (steps 200) (name "random-walks"))
  "Random walks of at least STEPS steps, original against shorter steps, for
SAMPLES seeds from FIRST-SEED."
  (cram-xform.evaluation:make-experiment
   :name name
   :description "Random walks: the transformed walker takes shorter steps."
   :variants '("original" "transformed")
   :seeds (alexandria:iota samples :start first-seed)
   :systems '("cram-xform/tests/evaluation")
   :setup-seed 7
   :setup-function (lambda () (setf *step-scale* (+ 0.7d0 (random 0.1d0))))
   :sample-function (lambda (variant seed) (random-walk-sample variant seed steps))))

(cram-xform.evaluation:define-experiment failing-setup-experiment ()
  "An experiment whose setup fails, wherever it runs."
  (cram-xform.evaluation:make-experiment
   :name "failing-setup" :variants '("original") :seeds '(1 2)
   :systems '("cram-xform/tests/evaluation")
   :setup-function (lambda () (error "The kitchen could not be loaded."))
   :sample-function (lambda (variant seed) (random-walk-sample variant seed 10))))

(cram-xform.evaluation:define-experiment worker-killing-experiment (&key runner-pid)
  "An experiment whose sample for seed 2 ends the process it runs in, unless
that is the runner's process RUNNER-PID: a sample that crashes its worker."
  (cram-xform.evaluation:make-experiment
   :name "worker-killing" :variants '("original") :seeds '(1 2)
   :systems '("cram-xform/tests/evaluation")
   :sample-function (lambda (variant seed)
                      (when (and (= seed 2) (/= runner-pid (sb-posix:getpid)))
                        (sb-ext:exit :code 3 :abort t))
                      (random-walk-sample variant seed 10))))
