;;;; The plan macros: seq, par, pursue, try-all and try-in-order.

(in-package #:cram-xform.language)

;;; Projection runs in one thread, so the branches of par, pursue and try-all
;;; run one after the other in the order they are written: a legal
;;; interleaving of parallel branches, and a deterministic one, which keeps a
;;; seed's run reproducible.  The tree still records them as parallel
;;; branches: one node `(par)', `(pursue)' or `(try-all)' whose children are
;;; the branches `(branch 1)', `(branch 2)', ..., all created when the macro
;;; starts; a branch that never runs because the macro was decided before
;;; it ends evaporated.

(defmacro seq (&body forms)
  "Run FORMS one after the other; fail when one fails, succeed with the last
one's values when all succeed."
  `(progn ,@forms))

(defun branch-entries (forms)
  "The code of a list of (form sexp function) for the branches FORMS."
  `(list ,@(loop for form in forms
                 for index from 1
                 collect `(list '(branch ,index) ',form (lambda () ,form)))))

(defun run-branches-unrecorded (kind functions)
  "Run the branch FUNCTIONS of a KIND macro outside any task tree."
  (ecase kind
    (:par (let ((values '()))
            (dolist (function functions (values-list values))
              (setf values (multiple-value-list (funcall function))))))
    (:pursue (and functions (funcall (first functions))))
    (:try-all (let ((failures '()))
                (dolist (function functions
                                  (error 'composite-failure :failures (nreverse failures)))
                  (handler-case (return-from run-branches-unrecorded (funcall function))
                    (plan-failure (failure) (push failure failures))))))))

(defun run-branches (kind branches)
  "Run BRANCHES, each (form sexp function), as the parallel branches of the
KIND (:par, :pursue or :try-all) macro whose node is running."
  (let ((frame *current-frame*))
    (if (null frame)
        (run-branches-unrecorded kind (mapcar #'third branches))
        (let* ((tree (frame-tree frame))
               (pending (loop for (form sexp function) in branches
                              for cell = (frame-child-cell frame form sexp function '())
                              when cell
                                collect cell)))
          (dolist (cell pending)
            (reach-node tree (car cell)))
          (flet ((run-next ()
                   (run-code-child frame (pop pending))))
            (unwind-protect
                 (ecase kind
                   (:par (let ((values '()))
                           (loop while pending
                                 do (setf values (multiple-value-list (run-next))))
                           (values-list values)))
                   (:pursue (when pending (run-next)))
                   (:try-all (let ((failures '()))
                               (loop while pending
                                     do (handler-case (return-from run-branches (run-next))
                                          (plan-failure (failure) (push failure failures))))
                               (error 'composite-failure :failures (nreverse failures)))))
              (dolist (cell pending)
                (evaporate-node tree (car cell)))))))))

(defun expand-parallel (kind name forms)
  "The code of the KIND plan macro NAME on FORMS."
  `(call-as-task '(,name) '(,name ,@forms)
                 (lambda () (run-branches ,kind ,(branch-entries forms)))
                 '()))

(defmacro par (&body forms)
  "Run FORMS as parallel branches; fail when one fails, succeed with the last
branch's values when all succeed.  In projection the branches run one after
the other, in order; a failure leaves the branches after it evaporated."
  (expand-parallel :par 'par forms))

(defmacro pursue (&body forms)
  "Run FORMS as parallel branches; succeed or fail as the first branch to end
does, leaving the others evaporated.  In projection the branches run in
order, so the first branch decides."
  (expand-parallel :pursue 'pursue forms))

(defmacro try-all (&body forms)
  "Run FORMS as parallel branches; succeed with the first that succeeds,
leaving the rest evaporated; when all fail, fail with a `composite-failure'
of their failures.  In projection the branches run in order."
  (expand-parallel :try-all 'try-all forms))

(defmacro try-in-order (&body forms)
  "Run FORMS one after the other until one succeeds and return its values;
when all fail, fail with a `composite-failure' of their failures."
  (let ((failures (gensym "FAILURES"))
        (block-name (gensym "TRY-IN-ORDER")))
    `(block ,block-name
       (let ((,failures '()))
         ,@(mapcar (lambda (form)
                     `(handler-case (return-from ,block-name ,form)
                        (plan-failure (failure) (push failure ,failures))))
                   forms)
         (fail 'composite-failure :failures (reverse ,failures))))))
