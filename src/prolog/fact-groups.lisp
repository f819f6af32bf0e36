;;;; Fact groups: def-fact-group and <-, redefinition, and who may define which functor.

(in-package #:cram-xform.prolog)

;;; Clauses are defined in named fact groups, as in CRAM.  Defining a group
;;; again replaces all its clauses (so a file can be reloaded); its clauses
;;; keep their place among those of other groups.  A functor belongs to the
;;; groups that define it: a second group may define it too only when the
;;; functor is declared extendable, by the new group or by every group that
;;; already defines it.  Functors are compared by name.

(defstruct (fact-group (:constructor make-fact-group (name extendable predicates))
                       (:copier nil))
  "A defined fact group: its NAME, the names of the functors it declares
EXTENDABLE, and its clauses as ((predicate . clauses) ...)."
  name extendable predicates)

(defvar *fact-groups* (make-hash-table :test 'eq)
  "The fact groups by name.")

(defvar *fact-group-lock* (sb-thread:make-mutex :name "Prolog fact groups")
  "Held while fact groups are defined or removed.")

(defun check-functor-free (predicate group extendable)
  "Signal an error unless the fact group GROUP, declaring the functor names
EXTENDABLE extendable, may define clauses of PREDICATE."
  (let ((name (predicate-name predicate)))
    (when (control-construct-p (make-symbol name))
      (error 'fact-group-conflict :functor name :group group
                                  :owners "a built-in control construct"))
    (when (eq (predicate-kind predicate) :lisp)
      (error 'fact-group-conflict :functor name :group group
                                  :owners (format nil "defined in Lisp (a ~(~a~))"
                                                  (first (predicate-definer predicate)))))
    (let ((owners (remove group (mapcar #'car (predicate-groups predicate)))))
      (unless (or (null owners)
                  (member name extendable :test #'string=)
                  (every (lambda (owner)
                           (member name (fact-group-extendable (gethash owner *fact-groups*))
                                   :test #'string=))
                         owners))
        (error 'fact-group-conflict :functor name :group group :owners owners)))))

(defun set-group-clauses (predicate group clauses)
  "Make CLAUSES (possibly none) the clauses GROUP gives PREDICATE."
  (let ((entry (assoc group (predicate-groups predicate))))
    (cond ((and entry clauses) (setf (cdr entry) clauses))
          (entry (setf (predicate-groups predicate) (remove entry (predicate-groups predicate))))
          (clauses (setf (predicate-groups predicate)
                         (append (predicate-groups predicate) (list (cons group clauses)))))))
  (rebuild-predicate-indexes predicate))

(defun add-fact-group (name extendable-functors clauses)
  "Define the fact group NAME with CLAUSES, a list of (head . body), in
place of its previous definition; EXTENDABLE-FUNCTORS may be defined by
other groups too."
  (dolist (functor extendable-functors)
    (unless (and functor (symbolp functor) (not (is-var functor)))
      (error 'prolog-syntax-error :form functor :context (list 'def-fact-group name)
                                  :reason "an extendable functor must be a symbol")))
  (let* ((compiled (mapcar (lambda (clause) (compile-clause (car clause) (cdr clause) name))
                           clauses))
         (extendable (mapcar #'symbol-name extendable-functors))
         (by-predicate '()))
    (dolist (clause compiled)
      (let* ((predicate (ensure-predicate (car (clause-head clause))))
             (entry (assoc predicate by-predicate)))
        (if entry
            (push clause (cdr entry))
            (push (list predicate clause) by-predicate))))
    (setf by-predicate (nreverse (mapcar (lambda (entry) (cons (car entry) (reverse (cdr entry))))
                                         by-predicate)))
    (sb-thread:with-mutex (*fact-group-lock*)
      (loop for (predicate) in by-predicate
            do (check-functor-free predicate name extendable))
      (let ((old (gethash name *fact-groups*)))
        (when old
          (loop for (predicate) in (fact-group-predicates old)
                unless (assoc predicate by-predicate)
                  do (set-group-clauses predicate name '()))))
      (loop for (predicate . predicate-clauses) in by-predicate
            do (set-group-clauses predicate name predicate-clauses))
      (setf (gethash name *fact-groups*) (make-fact-group name extendable by-predicate))))
  name)

(defun remove-fact-group (name)
  "Remove the fact group NAME and its clauses; true when it was defined."
  (sb-thread:with-mutex (*fact-group-lock*)
    (let ((group (gethash name *fact-groups*)))
      (when group
        (loop for (predicate) in (fact-group-predicates group)
              do (set-group-clauses predicate name '()))
        (remhash name *fact-groups*)
        t))))

(defmacro <- (head &body body)
  "A clause: HEAD holds when every goal of BODY does.  Only inside
DEF-FACT-GROUP."
  (declare (ignore body))
  `(error "The clause for ~s is outside a def-fact-group." ',head))

(defun clause-form-p (form)
  "True when FORM is written (<- ...), the <- read in any package."
  (and (consp form) (symbolp (car form)) (string= (symbol-name (car form)) "<-")))

(defmacro def-fact-group (name (&rest extendable-functors) &body forms)
  "Define the fact group NAME, replacing any previous definition of it.
FORMS are clauses (<- head goal ...) (with <- of any package), or Lisp forms,
such as macros, that expand into clauses.  EXTENDABLE-FUNCTORS names the
functors that other fact groups may define clauses for as well."
  (let ((clauses (gensym "CLAUSES")))
    `(let ((,clauses '()))
       (macrolet ((<- (head &body body)
                    `(push (cons ',head ',body) ,',clauses)))
         ,@(mapcar (lambda (form)
                     (if (clause-form-p form) (cons '<- (rest form)) form))
                   forms))
       (add-fact-group ',name ',extendable-functors (reverse ,clauses)))))
