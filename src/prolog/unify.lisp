;;;; Unification of patterns under binding alists, for predicates written in Lisp.

(in-package #:cram-xform.prolog)

;;; The prover itself unifies terms in place (machine.lisp); this unifier
;;; works on patterns with ?variables and a binding set, as CRAM's does, for
;;; handlers (def-prolog-handler) that build their solutions as binding sets.
;;; It follows chains of bindings instead of substituting whole terms, so a
;;; unification costs the size of the terms, not more; there is no occurs
;;; check.  Atoms unify when EQUAL (symbols by identity, strings by their
;;; characters); lazy lists unify as the lists they stand for.

(defun unify-variable (variable value bindings)
  "Unify the pattern variable VARIABLE with VALUE under BINDINGS."
  (let ((binding (assoc variable bindings)))
    (cond (binding (unify-patterns (cdr binding) value bindings))
          ((and (is-var value) (not (is-unnamed-var value)) (assoc value bindings))
           (unify-patterns variable (cdr (assoc value bindings)) bindings))
          ((eq variable value) (values bindings t))
          (t (values (acons variable value bindings) t)))))

(defun unify-patterns (lhs rhs bindings)
  "Unify LHS and RHS under BINDINGS: the extended bindings and T, or NIL and NIL."
  ;; Lists are walked element by element in a loop, elements recursively.
  (loop
    (cond ((or (is-unnamed-var lhs) (is-unnamed-var rhs)) (return (values bindings t)))
          ((eq lhs rhs) (return (values bindings t)))
          ((is-var lhs) (return (unify-variable lhs rhs bindings)))
          ((is-var rhs) (return (unify-variable rhs lhs bindings)))
          ((and (consp lhs) (consp rhs))
           (multiple-value-bind (new-bindings matched) (unify-patterns (car lhs) (car rhs) bindings)
             (unless matched
               (return (values nil nil)))
             (setf bindings new-bindings
                   lhs (lazy-cdr lhs)
                   rhs (lazy-cdr rhs))))
          ((or (consp lhs) (consp rhs)) (return (values nil nil)))
          ((equal lhs rhs) (return (values bindings t)))
          (t (return (values nil nil))))))

(defun unify (lhs rhs &optional bindings)
  "Unify the patterns LHS and RHS under the binding set BINDINGS.  Two values:
BINDINGS extended so that both patterns are equal under them, and T; or NIL
and NIL when they do not unify.  ?_ unifies with anything and binds nothing."
  (unify-patterns lhs rhs bindings))

(defun unify-p (lhs rhs &optional bindings)
  "True when the patterns LHS and RHS unify under BINDINGS."
  (nth-value 1 (unify lhs rhs bindings)))
