;;;; Binding helpers: pattern variables (?x) and binding alists ((?x . value) ...), as in CRAM.

(in-package #:cram-xform.utilities)

;;; A pattern variable is a symbol whose name starts with ?, in any package;
;;; ?_ (in any package) is the unnamed variable, never bound.  A binding set
;;; is an alist ((variable . value) ...) whose values may contain variables
;;; bound further on in it.  Terms are walked through conses; a lazy tail
;;; (the unforced rest of a lazy list) is data and is never forced here.

(declaim (inline is-var))
(defun is-var (object)
  "True when OBJECT is a pattern variable: a symbol whose name starts with ?."
  (and (symbolp object)
       (let ((name (symbol-name object)))
         (and (plusp (length name)) (char= (char name 0) #\?)))))

(defun is-unnamed-var (object)
  "True when OBJECT is the unnamed variable ?_ (of any package)."
  (and (symbolp object) (string= (symbol-name object) "?_")))

(defun map-pattern-spine (function pattern)
  "PATTERN, a cons, with FUNCTION applied to each element of its list spine
and to the atom ending it (not to a lazy tail ending it, which is kept).
Walks the spine iteratively, so that long lists do not nest calls; shares
PATTERN when nothing changes."
  (let ((new-elements '())
        (changed nil)
        (cell pattern))
    (loop
      (let ((element (car cell)))
        (let ((new-element (funcall function element)))
          (unless (eq new-element element)
            (setf changed t))
          (push new-element new-elements)))
      (let ((rest (cdr cell)))
        (if (and (consp rest) (not (lazy-tail-p rest)))
            (setf cell rest)
            (let ((new-rest (if (or (null rest) (lazy-tail-p rest)) rest (funcall function rest))))
              (unless (eq new-rest rest)
                (setf changed t))
              (return (if changed
                          (let ((result new-rest))
                            (dolist (element new-elements result)
                              (setf result (cons element result))))
                          pattern))))))))

(defun resolve-pattern (pattern bindings resolving)
  "PATTERN with its variables replaced by their values in BINDINGS; RESOLVING
lists the variables whose values are being resolved, so that a cycle of
bindings leaves the variable in place instead of looping."
  (cond ((is-var pattern)
         (let ((binding (assoc pattern bindings)))
           (if (and binding (not (member pattern resolving)))
               (resolve-pattern (cdr binding) bindings (cons pattern resolving))
               pattern)))
        ((consp pattern)
         (map-pattern-spine (lambda (part) (resolve-pattern part bindings resolving)) pattern))
        (t pattern)))

(defun substitute-vars (pattern bindings)
  "PATTERN with every variable bound in BINDINGS replaced, recursively, by
its value.  Parts without bound variables are shared, not copied."
  (if bindings (resolve-pattern pattern bindings '()) pattern))

(defun var-value (variable bindings)
  "The value of VARIABLE in BINDINGS with the variables inside it replaced by
their values; VARIABLE itself when it is unbound; any other object is its own
value."
  (if (is-var variable)
      (resolve-pattern variable bindings '())
      variable))

(defun add-bdg (variable value bindings)
  "BINDINGS extended by VARIABLE bound to VALUE.  Two values: the binding set
and true, or NIL and NIL when VARIABLE is already bound to something not
EQUAL to VALUE.  Binding ?_ changes nothing."
  (cond ((is-unnamed-var variable) (values bindings t))
        ((assoc variable bindings)
         (if (equal (var-value variable bindings) value)
             (values bindings t)
             (values nil nil)))
        (t (values (acons variable value bindings) t))))

(defun vars-in (pattern)
  "The variables in PATTERN, each once, in the order they first occur."
  (let ((variables '()))
    (labels ((walk (pattern)
               (loop while (consp pattern)
                     do (walk (car pattern))
                        (setf pattern (if (lazy-tail-p (cdr pattern)) nil (cdr pattern))))
               (when (is-var pattern)
                 (pushnew pattern variables))))
      (walk pattern))
    (nreverse variables)))

(defun is-bound (pattern bindings)
  "True unless PATTERN is a variable with no value (or only a variable as its
value) in BINDINGS."
  (not (is-var (var-value pattern bindings))))

(defun is-ground (pattern bindings)
  "True when PATTERN, its variables replaced by their values in BINDINGS,
contains no variable."
  (null (vars-in (substitute-vars pattern bindings))))

(defmacro with-vars-bound (variables bindings &body body)
  "Run BODY with each of VARIABLES (pattern variables, unevaluated) bound as
a Lisp variable to its value in BINDINGS, or to itself when it is unbound."
  (let ((binding-set (gensym "BINDINGS")))
    `(let ((,binding-set ,bindings))
       (declare (ignorable ,binding-set))
       (let ,(loop for variable in variables
                   collect `(,variable (var-value ',variable ,binding-set)))
         (declare (ignorable ,@variables))
         ,@body))))

(defmacro with-vars-strictly-bound (variables bindings &body body)
  "Like WITH-VARS-BOUND, but signal an error naming the first of VARIABLES
that has no value in BINDINGS."
  `(with-vars-bound ,variables ,bindings
     ,@(loop for variable in variables
             collect `(when (is-var ,variable)
                        (error "The variable ~s has no value in the bindings." ',variable)))
     ,@body))
