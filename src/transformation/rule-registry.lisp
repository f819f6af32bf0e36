;;;; The rule registry (thesis section 3.2): registering, disabling, enabling and prioritizing transformation rules.

(in-package #:cram-xform.transformation)

;;; A transformation rule is a name and an applicability query.  The
;;; transformation is the function of that name: `apply-rules' calls it with
;;; the input schema, the lazy list of the query's solutions (binding sets),
;;; and the name of the top-level plan it works on.  The registry keeps the
;;; rules in priority order, highest first: a rule registered anew goes last,
;;; and `prioritize-rule' moves one before another.  Everything is checked
;;; when a rule is registered, so that applying rules finds no surprises.

(defstruct (rule-entry (:constructor make-rule-entry (name query))
                       (:copier nil)
                       (:predicate nil))
  "A registered rule: its NAME, the name of its transformation function, and
its applicability QUERY, a Prolog goal."
  (name nil :type symbol)
  (query nil))

(defvar *transformation-rules* (make-hash-table :test 'eq)
  "The registered rules, by name.")

(defvar *rule-priority* '()
  "The names of the registered rules, highest priority first.")

(defvar *disabled-transformation-rules* '()
  "The names of the registered rules `apply-rules' skips.")

(defvar *registry-lock* (sb-thread:make-mutex :name "transformation rules")
  "Held while the registry changes.")

(defmacro with-rule-registry ((&key (only nil only-p)) &body body)
  "Run BODY with a rule registry of its own, a copy of the current one: the
rules BODY registers, disables or prioritizes are gone after it.  With ONLY
(a list of registered rule names, evaluated), the copy holds just those
rules, enabled, in that order of priority."
  `(call-with-rule-registry (lambda () ,@body) ,only-p ,only))

(defun call-with-rule-registry (function only-p only)
  "Call FUNCTION with a copy of the registry (see `with-rule-registry')."
  (let ((rules (make-hash-table :test 'eq))
        priority disabled)
    (sb-thread:with-mutex (*registry-lock*)
      (setf priority (copy-list (if only-p only *rule-priority*))
            disabled (if only-p '() (copy-list *disabled-transformation-rules*)))
      (dolist (name priority)
        (setf (gethash name rules)
              (or (gethash name *transformation-rules*)
                  (error 'unknown-transformation-rule :rule name :operation "select")))))
    (when (/= (length priority) (length (remove-duplicates priority)))
      (error "The rules ~s name a rule more than once." priority))
    (let ((*transformation-rules* rules)
          (*rule-priority* priority)
          (*disabled-transformation-rules* disabled)
          (*registry-lock* (sb-thread:make-mutex :name "transformation rules")))
      (funcall function))))

(defun check-transformation-function (name)
  "Signal `missing-transformation-function' unless NAME names a function
that can be called with an input schema and a top-level plan's name."
  (flet ((refuse (control &rest arguments)
           (error 'missing-transformation-function
                  :rule name :reason (apply #'format nil control arguments))))
    (unless (and name (symbolp name) (not (keywordp name)))
      (refuse "its name must be a symbol naming its transformation function, not ~s" name))
    (cond ((special-operator-p name) (refuse "~s is a special operator, not a function" name))
          ((macro-function name) (refuse "~s is a macro, not a function" name))
          ((not (fboundp name)) (refuse "there is no function ~s (define it before registering it)" name)))
    (multiple-value-bind (required optional rest)
        (lambda-list-counts (sb-introspect:function-lambda-list (fdefinition name)))
      (unless (and (<= required 2) (or rest (>= (+ required optional) 2)))
        (refuse "its function ~s must take two arguments, the input schema and the top-level ~
                 plan's name; its lambda list is ~s"
                name (sb-introspect:function-lambda-list (fdefinition name)))))))

(defun lambda-list-counts (lambda-list)
  "The numbers of required and optional parameters of LAMBDA-LIST, and
whether it takes any number more (&rest, &body or &key count as that)."
  (let ((required 0) (optional 0) (state :required) (rest nil))
    (dolist (element lambda-list (values required optional rest))
      (case element
        (&optional (setf state :optional))
        ((&rest &body &key) (setf rest t state :done))
        ((&aux &allow-other-keys) (setf state :done))
        (t (case state
             (:required (incf required))
             (:optional (incf optional))))))))

(defun check-applicability-query (name query)
  "Signal `invalid-applicability-query' unless QUERY is a goal that can run:
it parses and calls, directly or through the clauses it reaches, only
defined predicates with numbers of arguments they take (prolog:check-query).
Nothing is proved."
  (unless (and (consp query) (alexandria:proper-list-p query))
    (error 'invalid-applicability-query :rule name :query query :cause nil))
  (handler-case (prolog:check-query query)
    (prolog:prolog-error (condition)
      (error 'invalid-applicability-query :rule name :query query :cause condition))))

(defun register-rule (name query)
  "Register (or update) the rule NAME with the applicability QUERY; see
`register-transformation-rule'.  Returns NAME."
  (check-transformation-function name)
  (check-applicability-query name query)
  (sb-thread:with-mutex (*registry-lock*)
    (setf (gethash name *transformation-rules*) (make-rule-entry name query))
    (unless (member name *rule-priority*)
      (setf *rule-priority* (append *rule-priority* (list name)))))
  name)

(defmacro register-transformation-rule (name applicability-query)
  "Register the transformation rule NAME (a symbol, not evaluated): the
function NAME is its transformation, and APPLICABILITY-QUERY (evaluated) the
Prolog goal whose solutions decide whether it applies and make its input
schema.  `apply-rules' calls (NAME input-schema top-level-name), the input
schema being the lazy list of the query's solutions.  The query may use
(top-level-name ?name) and (top-level-path ?path), which answer for the plan
the rules are applied to.  Signals `missing-transformation-function' or
`invalid-applicability-query' when the function or the query is not fit.
Registering a rule again updates its query and keeps its priority; a new
rule has the lowest.  Returns NAME."
  `(register-rule ',name ,applicability-query))

(defun registered-rule (name operation)
  "The registered rule NAME; `unknown-transformation-rule' for OPERATION otherwise."
  (or (gethash name *transformation-rules*)
      (error 'unknown-transformation-rule :rule name :operation operation)))

(defun unregister-transformation-rule (name)
  "Remove the rule NAME from the registry.  Returns true when it was registered."
  (sb-thread:with-mutex (*registry-lock*)
    (setf *rule-priority* (remove name *rule-priority*)
          *disabled-transformation-rules* (remove name *disabled-transformation-rules*))
    (remhash name *transformation-rules*)))

(defun disable-transformation-rule (name)
  "Make `apply-rules' skip the registered rule NAME.  Returns NAME."
  (registered-rule name "disable")
  (sb-thread:with-mutex (*registry-lock*)
    (pushnew name *disabled-transformation-rules*))
  name)

(defun enable-transformation-rule (name)
  "Make `apply-rules' consider the registered rule NAME again.  Returns NAME."
  (registered-rule name "enable")
  (sb-thread:with-mutex (*registry-lock*)
    (setf *disabled-transformation-rules* (remove name *disabled-transformation-rules*)))
  name)

(defun prioritize-rule (superior-rule inferior-rule)
  "Give the registered rule SUPERIOR-RULE priority over INFERIOR-RULE: when
both apply, `apply-rules' applies SUPERIOR-RULE.  SUPERIOR-RULE moves just
before INFERIOR-RULE unless it is before it already; the order of the other
rules stays.  Returns the names of the rules in priority order."
  (registered-rule superior-rule "prioritize")
  (registered-rule inferior-rule "prioritize")
  (when (eq superior-rule inferior-rule)
    (error "Cannot give the transformation rule ~s priority over itself." superior-rule))
  (sb-thread:with-mutex (*registry-lock*)
    (let ((order *rule-priority*))
      (when (> (position superior-rule order) (position inferior-rule order))
        (let* ((without (remove superior-rule order))
               (index (position inferior-rule without)))
          (setf *rule-priority*
                (append (subseq without 0 index) (list superior-rule) (nthcdr index without))))))
    (copy-list *rule-priority*)))

(defun transformation-rules ()
  "The names of the registered rules, highest priority first."
  (copy-list *rule-priority*))

(defun transformation-rule-enabled-p (name)
  "True when the registered rule NAME is not disabled."
  (registered-rule name "ask about")
  (not (member name *disabled-transformation-rules*)))

(defun enabled-transformation-rules ()
  "The names of the registered rules that are not disabled, highest priority first."
  (remove-if (lambda (name) (member name *disabled-transformation-rules*)) *rule-priority*))

(defun transformation-rule-query (name)
  "The applicability query of the registered rule NAME."
  (rule-entry-query (registered-rule name "read the query of")))
