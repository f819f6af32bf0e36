;;;; make run: all the thesis' experiments in one go (see cram-xform.evaluation:run-thesis-experiments).

(load (merge-pathnames "setup.lisp" *load-truename*))
(cl-user::load-strictly "cram-xform/evaluation")

(handler-case
    (progn
      (apply #'cram-xform.evaluation:run-thesis-experiments
             (cram-xform.evaluation:run-options-from-environment))
      (uiop:quit 0))
  ((or cram-xform.evaluation:experiment-error cram-xform.evaluation:runner-error) (condition)
    (format *error-output* "~&make run: ~a~%" condition)
    (uiop:quit 1)))
