;;;; Tests of the progress bar.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test the-progress-bar-counts-runs-and-ends-its-line
  (let ((text (with-output-to-string (stream)
                (let ((progress (cram-xform.evaluation::make-progress "walks" 4 1 stream)))
                  (dotimes (run 3) (cram-xform.evaluation::advance-progress progress))
                  (cram-xform.evaluation::finish-progress progress)))))
    (is (search "walks [#######" text))
    (is (search "1/4 runs" text))
    (is (search "4/4 runs" text))
    (is (search "runs/s" text))
    (is (search "done in" text))
    (is (char= #\Newline (char text (1- (length text)))))))

(test durations-read-as-clock-times
  (is (string= "0:09" (cram-xform.evaluation::format-duration 9.4d0)))
  (is (string= "2:01" (cram-xform.evaluation::format-duration 121)))
  (is (string= "1:00:00" (cram-xform.evaluation::format-duration 3600))))
