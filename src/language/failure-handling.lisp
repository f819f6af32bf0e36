;;;; Handling failures in plans: with-failure-handling, retry, with-retry-counters and do-retry.

(in-package #:cram-xform.language)

(defun split-or-clauses (clauses)
  "CLAUSES with each clause for (or type...) split into one clause per type."
  (loop for clause in clauses
        for type = (first clause)
        if (and (consp type) (eq (first type) 'or))
          append (loop for each-type in (rest type)
                       collect (cons each-type (rest clause)))
        else
          collect clause))

(defmacro with-failure-handling (clauses &body body)
  "Run BODY; when a failure of a type in CLAUSES, each (type (variable) form*),
leaves it, run that clause's forms with VARIABLE bound to the failure, before
anything is unwound, as with `handler-bind'.  A clause handles the failure by
calling (retry), which runs BODY again, or by a non-local exit such as
(return value) (BODY is in an implicit block named NIL); a clause that does
neither passes the failure on to the next handler outside.  Inner handlers see
a failure first.

The failed tasks inside BODY are already marked failed when a clause runs, and
tasks the clause runs (recovery actions) become children of the task that
established the handler, not of the task that failed."
  (let ((retry-tag (gensym "RETRY"))
        (frame (gensym "FRAME")))
    `(let ((,frame *current-frame*))
       (block nil
         (tagbody
            ,retry-tag
            (flet ((retry ()
                     (go ,retry-tag)))
              (declare (ignorable (function retry)))
              (return
                (handler-bind
                    ,(mapcar (lambda (clause)
                               (destructuring-bind (type (&optional variable) &body body) clause
                                 (multiple-value-bind (forms declarations) (alexandria:parse-body body)
                                   (let ((condition (or variable (gensym "CONDITION"))))
                                     `(,type
                                       (lambda (,condition)
                                         ,@(unless variable `((declare (ignore ,condition))))
                                         ,@declarations
                                         (let ((*current-frame* ,frame))
                                           ,@forms)))))))
                             (split-or-clauses clauses))
                  ,@body))))))))

(defmacro with-retry-counters (counter-definitions &body body)
  "Run BODY with the retry counters of COUNTER-DEFINITIONS, each (name
initial-count), where (do-retry name form*) runs FORMS and counts one retry
while NAME has retries left and returns NIL without running them when it has
none, (get-counter name) is the number of retries left and (reset-counter
name) restores the initial count.  The counters are not variables of BODY."
  (let ((counters (mapcar (lambda (definition)
                            (cons (first definition) (gensym (string (first definition)))))
                          counter-definitions)))
    `(let ,(mapcar (lambda (definition counter)
                     (list (cdr counter) (second definition)))
                   counter-definitions counters)
       (declare (ignorable ,@(mapcar #'cdr counters)))
       (macrolet ((do-retry (counter &body forms)
                    (let ((variable (cdr (assoc counter ',counters))))
                      (unless variable
                        (error "do-retry: ~s is not a retry counter of this with-retry-counters." counter))
                      `(when (> ,variable 0)
                         (decf ,variable)
                         ,@forms)))
                  (get-counter (counter)
                    (or (cdr (assoc counter ',counters))
                        (error "get-counter: ~s is not a retry counter." counter)))
                  (reset-counter (counter)
                    (let ((variable (cdr (assoc counter ',counters))))
                      (unless variable
                        (error "reset-counter: ~s is not a retry counter." counter))
                      `(setf ,variable ,(second (assoc counter ',counter-definitions))))))
         ,@body))))

;;; Outside their macros these names say what went wrong; inside, the macros
;;; shadow them lexically.

(defun retry ()
  "Inside a clause of `with-failure-handling': run its body again."
  (error "cpl:retry called outside the clauses of cpl:with-failure-handling."))

(defmacro do-retry (counter &body forms)
  "Inside `with-retry-counters': run FORMS and count one retry of COUNTER
while it has retries left; return NIL without running them otherwise."
  (declare (ignore forms))
  (error "cpl:do-retry ~s used outside cpl:with-retry-counters." counter))

(defmacro get-counter (counter)
  "Inside `with-retry-counters': the number of retries COUNTER has left."
  (error "cpl:get-counter ~s used outside cpl:with-retry-counters." counter))

(defmacro reset-counter (counter)
  "Inside `with-retry-counters': give COUNTER its initial number of retries again."
  (error "cpl:reset-counter ~s used outside cpl:with-retry-counters." counter))
