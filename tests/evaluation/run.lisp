;;;; Tests of running one sample in this process.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun sample-experiment (sample-function)
  "An experiment of one variant whose samples SAMPLE-FUNCTION runs."
  (cram-xform.evaluation:make-experiment :name "samples" :variants '("original") :seeds '(1 2)
                                         :sample-function sample-function))

(test a-sample-runs-with-the-random-state-of-its-seed
  (let* ((experiment (sample-experiment (lambda (variant seed)
                                          (declare (ignore variant seed))
                                          (list :actions (random 1000000)))))
         (first (cram-xform.evaluation:run-sample experiment "original" 5))
         (again (cram-xform.evaluation:run-sample experiment "original" 5))
         (other (cram-xform.evaluation:run-sample experiment "original" 6)))
    (is (eq :succeeded (cram-xform.evaluation:run-status first)))
    (is (= (cram-xform.evaluation:run-metric first :actions)
           (cram-xform.evaluation:run-metric again :actions)))
    (is (/= (cram-xform.evaluation:run-metric first :actions)
            (cram-xform.evaluation:run-metric other :actions)))
    (is (= (cram-xform.evaluation:run-metric first :actions)
           (let ((*random-state* (sb-ext:seed-random-state 5))) (random 1000000))))))

(test a-sample-that-signals-is-a-failed-error-run
  (let ((run (cram-xform.evaluation:run-sample
              (sample-experiment (lambda (variant seed)
                                   (error "The ~a gripper slipped at seed ~d." variant seed)))
              "original" 3)))
    (is (eq :failed (cram-xform.evaluation:run-status run)))
    (is (string= "The original gripper slipped at seed 3." (cram-xform.evaluation:run-failure run)))
    (is (null (cram-xform.evaluation:run-metrics run)))
    (is (cram-xform.evaluation:error-run-p run))))

(test metrics-must-be-a-property-list-of-reals-and-booleans
  (flet ((status-of (metrics)
           (cram-xform.evaluation:run-status
            (cram-xform.evaluation:run-sample
             (sample-experiment (lambda (variant seed) (declare (ignore variant seed)) metrics))
             "original" 1))))
    (is (eq :failed (status-of '(:actions))))
    (is (eq :failed (status-of '("actions" 1))))
    (is (eq :failed (status-of '(:actions "many"))))
    (is (eq :failed (status-of '(:actions 1 :actions 2))))
    (is (eq :succeeded (status-of '(:actions 1 :error nil))))))

(test booleans-become-one-and-zero-and-error-marks-an-error-run
  (let ((run (cram-xform.evaluation:run-sample
              (sample-experiment (lambda (variant seed) (declare (ignore variant seed))
                                   (list :error t :navigation-distance 3/2)))
              "original" 1)))
    (is (equal '(:error 1 :navigation-distance 1.5d0) (cram-xform.evaluation:run-metrics run)))
    (is (cram-xform.evaluation:error-run-p run)))
  (is (not (cram-xform.evaluation:error-run-p
            (cram-xform.evaluation:make-run :status :succeeded :metrics '(:error 0))))))

(test setup-runs-with-the-random-state-of-the-setup-seed
  (let ((drawn '()))
    (dotimes (attempt 2)
      (cram-xform.evaluation:run-setup
       (cram-xform.evaluation:make-experiment
        :name "setup" :variants '("original") :seeds '(1) :sample-function 'constant-sample
        :setup-seed 11 :setup-function (lambda () (push (random 1000000) drawn)))))
    (is (= 2 (length drawn)))
    (is (= (first drawn) (second drawn)))))

(test a-sample-may-note-what-went-wrong-in-a-finished-run
  (let ((run (cram-xform.evaluation:run-sample
              (sample-experiment (lambda (variant seed)
                                   (declare (ignore variant))
                                   (values (list :error t :actions seed)
                                           (format nil "fetching failed at seed ~d" seed))))
              "original" 4)))
    (is (eq :succeeded (cram-xform.evaluation:run-status run)))
    (is (string= "fetching failed at seed 4" (cram-xform.evaluation:run-failure run)))
    (is (equal '(:error 1 :actions 4) (cram-xform.evaluation:run-metrics run))))
  (is (null (cram-xform.evaluation:run-failure
             (cram-xform.evaluation:run-sample
              (sample-experiment (lambda (variant seed)
                                   (declare (ignore variant seed))
                                   (values (list :actions 1) :not-a-note)))
              "original" 1)))))
