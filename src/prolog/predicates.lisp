;;;; Predicates: the registry by name, their compiled clauses, the index by arity and first argument, calling them.

(in-package #:cram-xform.prolog)

;;; Prolog's namespace is flat: a predicate is known by its name, the
;;; SYMBOL-NAME of its functor, whatever package the functor was read in.
;;; A predicate is defined by clauses (from fact groups) or in Lisp (a
;;; handler or a primitive), never both.  Its clauses are kept per fact group
;;; and, for calling, per arity in a CLAUSE-INDEX that picks, from the first
;;; argument of a call, the clauses whose head can match it, in their order.

(defstruct (clause (:constructor make-clause
                       (head body group arity rest-p first-argument-kind
                        first-argument enter goal))
                   (:copier nil))
  "A compiled clause.  HEAD and BODY are its source; GROUP the fact group it
belongs to.  It takes ARITY arguments (at least ARITY when REST-P, its head
ending in a dotted variable).  FIRST-ARGUMENT-KIND is :variable, :cons or
:constant (then FIRST-ARGUMENT is the constant).  ENTER, a function of the
machine and the argument vector, matches the head and returns the clause's
new frame, or NIL; GOAL is the first goal of the body (NIL for a fact)."
  head body group
  (arity 0 :type fixnum)
  rest-p first-argument-kind first-argument
  (enter #'identity :type function)
  (goal nil :type (or null function)))

(defmethod print-object ((clause clause) stream)
  (print-unreadable-object (clause stream :type t)
    (format stream "~s~@[ :- ~{~s~^, ~}~]" (clause-head clause) (clause-body clause))))

(defstruct (clause-index (:constructor %make-clause-index) (:copier nil))
  "The clauses of one arity of a predicate, and which of them can match a
call by its first argument: BY-CONSTANT maps a constant to the clauses whose
first argument is that constant or a variable; VARIABLE-FIRST and
CONS-FIRST are the clauses for other constants and for conses.  Without
BY-CONSTANT (one clause, or arity 0), every call tries ALL."
  (all '() :type list)
  (by-constant nil)
  (variable-first '() :type list)
  (cons-first '() :type list))

(defun make-clause-index (clauses arity)
  "The index of CLAUSES, the clauses that take ARITY arguments, in their order."
  (if (or (null (rest clauses)) (zerop arity))
      (%make-clause-index :all clauses)
      (let ((by-constant (make-hash-table :test 'equal))
            (variable-first '())
            (cons-first '()))
        ;; Lists are built in reverse and turned round at the end.
        (dolist (clause clauses)
          (ecase (clause-first-argument-kind clause)
            (:variable
             (push clause variable-first)
             (push clause cons-first)
             (maphash (lambda (key matching)
                        (setf (gethash key by-constant) (cons clause matching)))
                      by-constant))
            (:cons (push clause cons-first))
            (:constant
             (let ((key (clause-first-argument clause)))
               (multiple-value-bind (matching found) (gethash key by-constant)
                 (setf (gethash key by-constant)
                       (cons clause (if found matching (copy-list variable-first)))))))))
        (maphash (lambda (key matching)
                   (setf (gethash key by-constant) (nreverse matching)))
                 by-constant)
        (%make-clause-index :all clauses :by-constant by-constant
                            :variable-first (nreverse variable-first)
                            :cons-first (nreverse cons-first)))))

(declaim (inline select-clauses))
(defun select-clauses (index arguments)
  "The clauses of INDEX that can match a call with ARGUMENTS."
  (let ((by-constant (clause-index-by-constant index)))
    (if (null by-constant)
        (clause-index-all index)
        (let ((first (deref (svref arguments 0))))
          (cond ((logic-variable-p first) (clause-index-all index))
                ((consp first) (clause-index-cons-first index))
                (t (gethash first by-constant (clause-index-variable-first index))))))))

(defstruct (predicate (:constructor make-predicate (name)) (:copier nil))
  "A predicate, known by NAME (a string).  KIND is :undefined, :clauses or
:lisp.  For :clauses, GROUPS holds ((fact-group . clauses) ...) in the order
the groups were first defined, INDEXES the clause index of each fixed arity
and VARIADIC the clauses taking any number of arguments from some arity on.
For :lisp, FUNCTION takes the vector of a call's arguments (which it must
read at once and not keep: the machine reuses it) and returns NIL
(failure), a generator of solutions, or anything else (one solution);
ARITY-RANGE is (minimum . maximum) of the arguments it takes (maximum NIL:
no limit); DEFINER says what defined it."
  (name "" :type simple-string)
  (kind :undefined)
  (groups '())
  (indexes #() :type simple-vector)
  (variadic '())
  (function nil)
  (arity-range nil)
  (definer nil))

(defmethod print-object ((predicate predicate) stream)
  (print-unreadable-object (predicate stream :type t)
    (format stream "~a ~(~a~)" (predicate-name predicate) (predicate-kind predicate))))

(defvar *predicates* (make-hash-table :test 'equal :synchronized t)
  "The predicates by name.")

(defun predicate-key (functor)
  "The name under which the predicate of FUNCTOR, a symbol, is known."
  (symbol-name functor))

(defun find-predicate (functor)
  "The predicate named like FUNCTOR, or NIL."
  (gethash (predicate-key functor) *predicates*))

(defun ensure-predicate (functor)
  "The predicate named like FUNCTOR, made (undefined) when there is none yet."
  (let ((key (predicate-key functor)))
    (or (gethash key *predicates*)
        (sb-ext:with-locked-hash-table (*predicates*)
          (or (gethash key *predicates*)
              (setf (gethash key *predicates*) (make-predicate key)))))))

(defun predicate-defined-p (predicate)
  "True when PREDICATE has clauses or a definition in Lisp."
  (not (eq (predicate-kind predicate) :undefined)))

(defun predicate-clauses (predicate)
  "All clauses of PREDICATE, group by group."
  (loop for (nil . clauses) in (predicate-groups predicate) append clauses))

(defun rebuild-predicate-indexes (predicate)
  "Recompute PREDICATE's kind and clause indexes from its groups' clauses."
  (let* ((clauses (predicate-clauses predicate))
         (variadic (remove-if-not #'clause-rest-p clauses))
         (top-arity (reduce #'max clauses :key #'clause-arity :initial-value -1))
         (indexes (make-array (1+ top-arity) :initial-element nil)))
    (loop for arity from 0 to top-arity
          for matching = (remove-if-not (lambda (clause)
                                          (if (clause-rest-p clause)
                                              (<= (clause-arity clause) arity)
                                              (= (clause-arity clause) arity)))
                                        clauses)
          when matching
            do (setf (svref indexes arity) (make-clause-index matching arity)))
    (setf (predicate-indexes predicate) indexes
          (predicate-variadic predicate) variadic
          (predicate-kind predicate) (cond (clauses :clauses)
                                           ((predicate-function predicate) :lisp)
                                           (t :undefined)))
    predicate))

(defun predicate-index (predicate arity)
  "The clause index of PREDICATE for calls with ARITY arguments, or NIL."
  (let ((indexes (predicate-indexes predicate)))
    (if (< arity (length indexes))
        (svref indexes arity)
        (let ((variadic (remove-if-not (lambda (clause) (<= (clause-arity clause) arity))
                                       (predicate-variadic predicate))))
          (when variadic
            (make-clause-index variadic arity))))))

(defun call-goal-form (predicate arguments)
  "The goal calling PREDICATE with ARGUMENTS, for messages: the functor a
symbol of the predicate's name, unbound variables ?symbols."
  (let ((map (make-variable-map)))
    (cons (make-symbol (predicate-name predicate))
          (map 'list (lambda (argument) (export-term argument map)) arguments))))

(defun try-clause (machine clause arguments continuation cut-barrier)
  "Enter CLAUSE with ARGUMENTS: when its head matches, set MACHINE's
registers to run its body, going on with CONTINUATION once it is done, and
return true."
  (let ((frame (funcall (clause-enter clause) machine arguments)))
    (when frame
      (setf (machine-goal machine) (clause-goal clause)
            (machine-frame machine) frame
            (machine-cut-barrier machine) cut-barrier
            (machine-continuation machine) continuation)
      t)))

(defun resume-clauses (machine choicepoint)
  "Resume CHOICEPOINT by trying the next of the clauses a call had left."
  (let* ((remaining (choicepoint-data choicepoint))
         (clause (first remaining)))
    (if (rest remaining)
        (setf (choicepoint-data choicepoint) (rest remaining))
        (pop-choicepoint machine choicepoint))
    (try-clause machine clause (choicepoint-extra choicepoint)
                (choicepoint-continuation choicepoint)
                (choicepoint-previous choicepoint))))

(defun call-predicate (machine predicate arguments next)
  "Call PREDICATE with the vector ARGUMENTS from a goal whose successor in
its body is NEXT; true when the machine can go on."
  (case (predicate-kind predicate)
    (:clauses
     (let ((index (predicate-index predicate (length arguments))))
       (unless index
         (error 'undefined-predicate :name (predicate-name predicate)
                                     :arity (length arguments)
                                     :goal (call-goal-form predicate arguments)))
       (let ((candidates (select-clauses index arguments)))
         (when candidates
           (let ((continuation (if next
                                   (make-continuation next (machine-frame machine)
                                                      (machine-cut-barrier machine)
                                                      (machine-continuation machine))
                                   (machine-continuation machine)))
                 (cut-barrier (machine-choicepoints machine)))
             (when (rest candidates)
               (push-bare-choicepoint machine #'resume-clauses continuation
                                      (rest candidates) arguments))
             (try-clause machine (first candidates) arguments continuation cut-barrier))))))
    (:lisp
     (let ((result (funcall (the function (predicate-function predicate)) arguments)))
       (cond ((null result) nil)
             ((functionp result) (start-generator machine result next))
             (t (setf (machine-goal machine) next) t))))
    (t
     (error 'undefined-predicate :name (predicate-name predicate)
                                 :arity (length arguments)
                                 :goal (call-goal-form predicate arguments)))))
