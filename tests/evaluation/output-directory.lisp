;;;; Tests of the directory an evaluation writes into.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test a-relative-output-directory-is-taken-from-the-current-directory
  (let ((directory (cram-xform.evaluation::output-directory "results")))
    (is (uiop:absolute-pathname-p directory))
    (is (uiop:directory-pathname-p directory))
    (is (equal (merge-pathnames "results/" (uiop:getcwd)) directory)))
  (is (equal #p"/tmp/out/" (cram-xform.evaluation::output-directory "/tmp/out"))))

(test an-experiment-run-into-a-relative-directory-writes-its-report
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((experiment (cram-xform.evaluation:make-experiment
                       :name "relative" :variants '("original") :seeds '(1 2)
                       :sample-function (lambda (variant seed) (random-walk-sample variant seed 10))
                       :figures-function
                       (lambda (out)
                         (let ((path (merge-pathnames "picture.png" out)))
                           (alexandria:write-string-into-file "drawn" path :if-exists :supersede)
                           (list (cons "A picture" path)))))))
      (uiop:with-current-directory (directory)
        (cram-xform.evaluation:run-experiment experiment :out "out" :workers 0
                                                         :progress-stream nil :report-stream nil))
      (is (search "(picture.png)"
                  (alexandria:read-file-into-string (merge-pathnames "out/report.md" directory)))))))
