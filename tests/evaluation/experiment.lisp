;;;; Tests of experiment descriptions, their recipes and shards.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun constant-sample (variant seed)
  "A sample function for description tests."
  (declare (ignore variant))
  (list :actions seed))

(test make-experiment-keeps-its-description
  (let ((experiment (cram-xform.evaluation:make-experiment
                     :name "walks" :variants '("original" "transformed") :seeds '(3 1 2)
                     :sample-function 'constant-sample :systems '("cram-xform/tests/evaluation"))))
    (is (string= "walks" (cram-xform.evaluation:experiment-name experiment)))
    (is (equal '("original" "transformed") (cram-xform.evaluation:experiment-variants experiment)))
    (is (equal '(3 1 2) (cram-xform.evaluation:experiment-seeds experiment)))
    (is (null (cram-xform.evaluation:experiment-recipe experiment)))))

(test make-experiment-refuses-malformed-descriptions
  (flet ((attempt (&rest overrides)
           (apply #'cram-xform.evaluation:make-experiment
                  (append overrides (list :name "walks" :variants '("original") :seeds '(1)
                                          :sample-function 'constant-sample)))))
    (signals cram-xform.evaluation:experiment-error (attempt :name ""))
    (signals cram-xform.evaluation:experiment-error (attempt :name "a/b"))
    (signals cram-xform.evaluation:experiment-error (attempt :variants '()))
    (signals cram-xform.evaluation:experiment-error (attempt :variants '("a" "a")))
    (signals cram-xform.evaluation:experiment-error (attempt :seeds '(1 1)))
    (signals cram-xform.evaluation:experiment-error (attempt :seeds '(-1)))
    (signals cram-xform.evaluation:experiment-error (attempt :sample-function 42))
    (signals cram-xform.evaluation:experiment-error (attempt :systems '(:not-a-name)))))

(test define-experiment-records-the-recipe-that-rebuilds-it
  (let ((experiment (random-walk-experiment :samples 5 :first-seed 10)))
    (is (equal '(random-walk-experiment :samples 5 :first-seed 10)
               (cram-xform.evaluation:experiment-recipe experiment)))
    (is (equal '(10 11 12 13 14) (cram-xform.evaluation:experiment-seeds experiment)))
    (let ((rebuilt (apply (first (cram-xform.evaluation:experiment-recipe experiment))
                          (rest (cram-xform.evaluation:experiment-recipe experiment)))))
      (is (equal (cram-xform.evaluation:experiment-seeds experiment)
                 (cram-xform.evaluation:experiment-seeds rebuilt))))))

(test shards-split-the-seeds-between-them
  (is (equal '(1 4 7) (cram-xform.evaluation:shard-seeds '(1 2 3 4 5 6 7) "1/3")))
  (is (equal '(2 5) (cram-xform.evaluation:shard-seeds '(1 2 3 4 5 6 7) "2/3")))
  (is (equal '(3 6) (cram-xform.evaluation:shard-seeds '(1 2 3 4 5 6 7) "3/3")))
  (is (equal '(1 2 3) (cram-xform.evaluation:shard-seeds '(1 2 3) nil)))
  (is (equal '(1 2 3) (cram-xform.evaluation:shard-seeds '(1 2 3) "")))
  (dolist (bad '("0/2" "3/2" "1/0" "1" "a/b" "1/2x" 12))
    (signals cram-xform.evaluation:experiment-error (cram-xform.evaluation:parse-shard bad))))

(test experiment-samples-go-seed-by-seed
  (is (equal '(("original" 2) ("transformed" 2) ("original" 4) ("transformed" 4))
             (cram-xform.evaluation:experiment-samples
              (random-walk-experiment :samples 4 :first-seed 1) :shard "2/2"))))
