;;;; Tests of the plan failure conditions and fail.

(in-package #:cram-xform.language.tests)

(in-suite language)

(defun failure-of (function)
  "The condition FUNCTION signals."
  (handler-case (progn (funcall function) nil)
    (serious-condition (condition) condition)))

(test fail-makes-the-failure-it-is-given
  (let ((plain (failure-of (lambda () (cpl:fail)))))
    (is (typep plain 'cpl:simple-plan-failure))
    (is (equal "Plan failure." (princ-to-string plain))))
  (is (equal "no cup at 3" (princ-to-string (failure-of (lambda () (cpl:fail "no cup at ~a" 3))))))
  (let ((typed (failure-of (lambda () (cpl:fail 'common-fail:object-not-found :object :cup)))))
    (is (typep typed 'common-fail:object-not-found))
    (is (eq :cup (common-fail:object-not-found-object typed))))
  (let ((condition (make-condition 'common-fail:ik-failure)))
    (is (eq condition (failure-of (lambda () (cpl:fail condition))))))
  (is (typep (failure-of (lambda () (cpl:fail (make-condition 'common-fail:ik-failure) :extra)))
             'error)))

(test plan-failures-are-not-lisp-errors
  (is (typep (make-condition 'cpl:simple-plan-failure) 'cpl:plan-failure))
  (is (not (typep (make-condition 'cpl:plan-failure) 'error)))
  (is (typep (make-condition 'cpl:plan-failure) 'serious-condition)))

(test a-composite-failure-lists-and-reports-its-failures
  (let* ((parts (list (make-condition 'common-fail:object-not-found :object :cup)
                      (make-condition 'common-fail:ik-failure)))
         (failure (make-condition 'cpl:composite-failure :failures parts)))
    (is (equal parts (cpl:composite-failures failure)))
    (is (search "All 2 alternatives failed" (princ-to-string failure)))
    (is (search "Object not found" (princ-to-string failure)))))
