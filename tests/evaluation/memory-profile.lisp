;;;; Tests of the memory profile of a worker over consecutive runs.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test a-memory-profile-reports-each-checkpoint
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((profile (cram-xform.evaluation:worker-memory-profile
                    (random-walk-experiment :samples 30 :steps 20)
                    :checkpoints '(10 30) :log-path (merge-pathnames "worker.log" directory))))
      (is (equal '(10 30) (mapcar (lambda (checkpoint) (getf checkpoint :runs)) profile)))
      (is (every (lambda (checkpoint) (plusp (getf checkpoint :heap-mb))) profile)))))

(test a-memory-profile-runs-the-samples-it-is-given-in-order
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((profile (cram-xform.evaluation:worker-memory-profile
                    (random-walk-experiment :samples 2 :steps 20)
                    :samples '(("original" 1) ("transformed" 1) ("original" 2) ("transformed" 2))
                    :log-path (merge-pathnames "worker.log" directory))))
      (is (equal '(4) (mapcar (lambda (checkpoint) (getf checkpoint :runs)) profile))))))
