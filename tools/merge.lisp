;;;; make merge: the runs of evaluations made apart (FROM="dir ...", e.g. shards) combined in OUT, with their reports.

(load (merge-pathnames "setup.lisp" *load-truename*))
(cl-user::load-strictly "cram-xform/evaluation")

(handler-case
    (let ((out (getf (cram-xform.evaluation:run-options-from-environment) :out)))
      (format t "~&Merged ~d new run~:p into ~a.~%"
              (cram-xform.evaluation:merge-evaluations
               (cram-xform.evaluation:merge-sources-from-environment) out)
              (uiop:native-namestring out))
      (uiop:quit 0))
  ((or cram-xform.evaluation:experiment-error cram-xform.evaluation:runner-error) (condition)
    (format *error-output* "~&make merge: ~a~%" condition)
    (uiop:quit 1)))
