;;;; Tests of src/transformation/rule-registry.lisp: registering, disabling, enabling and prioritizing rules, and bad registrations.

(in-package #:cram-xform.transformation.tests)

(def-suite rule-registry :in transformation
  :description "The transformation rule registry.")

(in-suite rule-registry)

(defmacro with-empty-registry (() &body body)
  "Run BODY with a registry of its own that holds no rule."
  `(plt:with-rule-registry (:only '())
     ,@body))

(test the-three-rules-are-registered-and-enabled
  (is (equal '(plt:both-hands-rule plt:tray-rule plt:environment-rule)
             (remove-if-not (lambda (name)
                              (member name '(plt:both-hands-rule plt:tray-rule plt:environment-rule)))
                            (plt:transformation-rules))))
  (is-true (every #'plt:transformation-rule-enabled-p
                  '(plt:both-hands-rule plt:tray-rule plt:environment-rule)))
  (is (equal '(plt::task-transporting-siblings plt::?first-transport plt::?second-transport)
             (plt:transformation-rule-query 'plt:both-hands-rule))))

(test a-registered-rule-goes-last-and-registering-again-keeps-its-place
  (with-empty-registry ()
    (is (eq 'swap-notes-rule (register-swap-notes-rule)))
    (register-shout-notes-rule)
    (is (equal '(swap-notes-rule shout-notes-rule) (plt:transformation-rules)))
    (plt:register-transformation-rule swap-notes-rule '(untransformed-note ?first))
    (is (equal '(swap-notes-rule shout-notes-rule) (plt:transformation-rules)))
    (is (equal '(untransformed-note ?first) (plt:transformation-rule-query 'swap-notes-rule)))
    (is-true (plt:unregister-transformation-rule 'swap-notes-rule))
    (is (equal '(shout-notes-rule) (plt:transformation-rules)))
    (is-false (plt:unregister-transformation-rule 'swap-notes-rule))))

(test a-rule-registry-of-its-own-leaves-the-outer-one-alone
  (plt:with-rule-registry ()
    (register-swap-notes-rule)
    (plt:disable-transformation-rule 'plt:tray-rule)
    (is (member 'swap-notes-rule (plt:transformation-rules)))
    (is-false (plt:transformation-rule-enabled-p 'plt:tray-rule)))
  (is (null (member 'swap-notes-rule (plt:transformation-rules))))
  (is-true (plt:transformation-rule-enabled-p 'plt:tray-rule))
  (plt:with-rule-registry (:only '(plt:environment-rule plt:both-hands-rule))
    (is (equal '(plt:environment-rule plt:both-hands-rule) (plt:transformation-rules))))
  (signals plt:unknown-transformation-rule
    (plt:with-rule-registry (:only '(no-such-rule)))))

(test disabling-and-enabling-a-rule
  (with-empty-registry ()
    (register-swap-notes-rule)
    (register-shout-notes-rule)
    (is (eq 'swap-notes-rule (plt:disable-transformation-rule 'swap-notes-rule)))
    (plt:disable-transformation-rule 'swap-notes-rule)
    (is (equal '(shout-notes-rule) (plt:enabled-transformation-rules)))
    (is-false (plt:transformation-rule-enabled-p 'swap-notes-rule))
    (plt:enable-transformation-rule 'swap-notes-rule)
    (is (equal '(swap-notes-rule shout-notes-rule) (plt:enabled-transformation-rules)))))

(test prioritizing-moves-the-superior-rule-just-before-the-inferior-one
  (with-empty-registry ()
    (register-swap-notes-rule)
    (register-shout-notes-rule)
    (plt:register-transformation-rule idle-rule '(true))
    (is (equal '(swap-notes-rule shout-notes-rule idle-rule) (plt:transformation-rules)))
    (is (equal '(swap-notes-rule idle-rule shout-notes-rule)
               (plt:prioritize-rule 'idle-rule 'shout-notes-rule)))
    (is (equal '(swap-notes-rule idle-rule shout-notes-rule)
               (plt:prioritize-rule 'swap-notes-rule 'shout-notes-rule))
        "a rule already before the other stays where it is")
    (is (equal '(shout-notes-rule swap-notes-rule idle-rule)
               (plt:prioritize-rule 'shout-notes-rule 'swap-notes-rule)))))

(test naming-a-rule-that-is-not-registered-signals-unknown-transformation-rule
  (with-empty-registry ()
    (register-swap-notes-rule)
    (dolist (call (list (lambda () (plt:disable-transformation-rule 'no-such-rule))
                        (lambda () (plt:enable-transformation-rule 'no-such-rule))
                        (lambda () (plt:prioritize-rule 'no-such-rule 'swap-notes-rule))
                        (lambda () (plt:prioritize-rule 'swap-notes-rule 'no-such-rule))
                        (lambda () (plt:transformation-rule-query 'no-such-rule))))
      (let ((condition (handler-case (progn (funcall call) nil)
                         (plt:unknown-transformation-rule (condition) condition))))
        (is-true condition)
        (when condition
          (is (eq 'no-such-rule (plt:transformation-rule-error-rule condition)))
          (is (search "NO-SUCH-RULE" (princ-to-string condition))))))
    (signals error (plt:prioritize-rule 'swap-notes-rule 'swap-notes-rule))))

(defmacro registration-condition (form)
  "The transformation-rule-error FORM signals, or NIL."
  `(handler-case (progn ,form nil)
     (plt:transformation-rule-error (condition) condition)))

(defmacro some-macro (x)
  "A macro, which no rule can be."
  x)

(defun one-argument-rule (input-schema)
  "A function of one argument, which no rule can be."
  input-schema)

(test a-rule-without-a-fitting-function-gets-missing-transformation-function-at-registration
  (with-empty-registry ()
    (dolist (condition (list (registration-condition
                              (plt:register-transformation-rule no-such-function '(true)))
                             (registration-condition
                              (plt:register-transformation-rule some-macro '(true)))
                             (registration-condition
                              (plt:register-transformation-rule one-argument-rule '(true)))
                             (registration-condition
                              (plt:register-transformation-rule :keyword-rule '(true)))))
      (is (typep condition 'plt:missing-transformation-function))
      (is (stringp (plt:missing-transformation-function-reason condition))))
    (is (search "NO-SUCH-FUNCTION"
                (princ-to-string (registration-condition
                                  (plt:register-transformation-rule no-such-function '(true))))))
    (is (null (plt:transformation-rules)) "nothing was registered")))

(test a-rule-whose-query-does-not-compile-gets-invalid-applicability-query-at-registration
  (with-empty-registry ()
    (flet ((check (query cause-type)
             (let ((condition (registration-condition (plt:register-transformation-rule idle-rule query))))
               (is (typep condition 'plt:invalid-applicability-query) "~s" query)
               (when (typep condition 'plt:invalid-applicability-query)
                 (is (eq 'idle-rule (plt:transformation-rule-error-rule condition)))
                 (is (equal query (plt:invalid-applicability-query-query condition)))
                 (is (typep (plt:invalid-applicability-query-cause condition) cause-type) "~s" query)
                 (is (search "IDLE-RULE" (princ-to-string condition)))))))
      (check 'task-transporting-siblings 'null)
      (check "(task ?x)" 'null)
      (check '(and (true) 5) 'prolog:prolog-syntax-error)
      (check '("task" ?x) 'prolog:prolog-syntax-error)
      (check '(no-such-predicate ?x) 'prolog:undefined-predicate)
      (check '(and (true) (not (no-such-predicate ?x))) 'prolog:undefined-predicate)
      ;; Defined predicates called with a number of arguments they do not take.
      (check '(task-targets-nearby ?a ?b) 'prolog:predicate-arity-error)
      (check '(and (top-level-name ?name) (task-transporting-siblings ?name ?first ?second))
             'prolog:undefined-predicate))
    (is (null (plt:transformation-rules)) "nothing was registered")))
