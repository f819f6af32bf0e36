;;;; Tests of the box plots drawn by gnuplot.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun png-file-p (path)
  "True when PATH is a file that starts with the PNG signature."
  (with-open-file (stream path :element-type '(unsigned-byte 8) :if-does-not-exist nil)
    (and stream
         (let ((signature (make-array 8 :element-type '(unsigned-byte 8))))
           (and (= 8 (read-sequence signature stream))
                (equalp signature #(137 80 78 71 13 10 26 10)))))))

(test box-plots-are-pngs-per-metric
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((plots (cram-xform.evaluation:write-box-plots
                  (summary-experiment)
                  (list (summary-run "original" 1 10d0) (summary-run "original" 2 12d0)
                        (summary-run "transformed" 1 6d0) (summary-run "transformed" 2 9d0))
                  directory)))
      ;; No run has a gripper distance: that plot is left out.
      (is (equal '("nav_dist" "actions") (mapcar #'pathname-name plots)))
      (is (every #'png-file-p plots)))))

(test a-failing-gnuplot-script-is-a-plot-error
  (signals cram-xform.evaluation:plot-error
    (cram-xform.evaluation::run-gnuplot "plot $nonexistent using 1:2")))
