;;;; make eval: one scenario, its original plan against the plan RULES make of it (see cram-xform.evaluation:evaluate).

(load (merge-pathnames "setup.lisp" *load-truename*))
(cl-user::load-strictly "cram-xform/evaluation")

(handler-case
    (progn
      (apply #'cram-xform.evaluation:evaluate
             (append (cram-xform.evaluation:scenario-options-from-environment)
                     (cram-xform.evaluation:run-options-from-environment)))
      (uiop:quit 0))
  ((or cram-xform.evaluation:experiment-error cram-xform.evaluation:runner-error) (condition)
    (format *error-output* "~&make eval: ~a~%" condition)
    (uiop:quit 1)))
