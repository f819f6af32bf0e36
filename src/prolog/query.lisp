;;;; Queries: (prolog query &optional bindings), a lazy list of binding sets computed as they are asked for.

(in-package #:cram-xform.prolog)

;;; A query runs in a machine of its own.  The lazy list of its solutions
;;; holds the machine in its unforced tail; each forced element is a binding
;;; set copied out of the machine, so a solution never shares structure with
;;; the search, and the machine keeps nothing of the solutions it handed
;;; out.  Once the query has no more solutions the machine is dropped.

(defstruct (query (:constructor make-query (source machine frame variables other-bindings))
                  (:copier nil))
  "A running query: its SOURCE, MACHINE, the FRAME of its variables, the
VARIABLES ((?symbol . slot) ...), the OTHER-BINDINGS (the initial bindings
of variables not in the query), and its STATUS: :new, :ready (between
solutions), :running, :done or :aborted."
  source machine frame variables other-bindings
  (status :new))

(defvar *compiled-queries* (make-hash-table :test 'eq :weakness :key :synchronized t)
  "The compiled form of the queries asked, by the query itself: a program
asks the same (quoted) query again and again.  A compiled goal is code, the
same for every run, and it refers to predicates by their objects, which a
redefinition changes in place; a predicate that disappears is still noticed
when it is called.")

(defun compiled-query (source)
  "The compiled form of the query SOURCE, made once per query form."
  (or (gethash source *compiled-queries*)
      (setf (gethash source *compiled-queries*) (compile-goal-term source :query))))

(defun start-query (source bindings)
  "A query of SOURCE, a goal, under the binding set BINDINGS, ready to run."
  (let* ((compiled (compiled-query source))
         (machine (make-machine))
         (frame (make-frame (compiled-goal-slot-count compiled)))
         (variables (compiled-goal-variables compiled))
         (map (make-variable-map)))
    (loop for (symbol . slot) in variables
          do (let ((variable (fresh-variable machine symbol)))
               (setf (svref frame slot) variable)
               (push (cons variable symbol) (variable-map-pairs map))))
    (let ((satisfiable
            (loop for (symbol . value) in bindings
                  for entry = (assoc symbol variables)
                  always (or (null entry)
                             (let* ((variable (svref frame (cdr entry)))
                                    (term (substitute-vars value bindings))
                                    (imported (import-term machine term map)))
                               ;; A term without ?symbols is imported as it
                               ;; is: bound as ground, no solution walks it.
                               (if (and (eq imported term) (eq (lvar-value variable) +unbound+))
                                   (bind machine variable term t)
                                   (machine-unify machine variable imported)))))))
      (setf (machine-goal machine) (and satisfiable (compiled-goal-goal compiled))
            (machine-frame machine) frame)
      (let ((query (make-query source machine frame variables
                               (remove-if (lambda (binding) (assoc (car binding) variables))
                                          bindings))))
        (unless satisfiable
          (setf (query-status query) :done))
        query))))

(defun solution-bindings (query)
  "The binding set of QUERY's current solution: its variables that are bound
(in the order they occur in the query), then the initial bindings of other
variables."
  (let ((map nil)
        (frame (query-frame query)))
    (flet ((unbound-symbol (variable)
             (variable-symbol variable (or map (setf map (make-variable-map))))))
      (let ((bindings
              (loop for (symbol . slot) in (query-variables query)
                    for variable = (svref frame slot)
                    for value = (deref variable)
                    unless (eq value variable)
                      collect (cons symbol
                                    ;; From the variable, not its value: a
                                    ;; value bound as ground is not walked.
                                    (cond ((consp value) (map-term #'unbound-symbol variable))
                                          ((logic-variable-p value) (unbound-symbol value))
                                          (t value))))))
        (let ((other-bindings (query-other-bindings query)))
          (if other-bindings (append bindings other-bindings) bindings))))))

(defun next-solution (query)
  "Compute QUERY's next solution.  Two values: its binding set and true, or
NIL and NIL when there are no more."
  (ecase (query-status query)
    (:done (values nil nil))
    (:aborted (error 'query-aborted :query (query-source query)))
    (:running (error "The Prolog query ~s was asked for a solution while computing one."
                     (query-source query)))
    ((:new :ready)
     (let ((machine (query-machine query))
           (first-time (eq (query-status query) :new))
           (completed nil))
       (setf (query-status query) :running)
       (unwind-protect
            (let* ((*machine* machine)
                   (found (if first-time
                              (run machine)
                              (and (backtrack machine) (run machine)))))
              (multiple-value-prog1
                  (if found
                      (values (solution-bindings query) t)
                      (values nil nil))
                (setf completed t)
                (if found
                    (setf (query-status query) :ready)
                    (setf (query-status query) :done
                          (query-machine query) nil
                          (query-frame query) nil))))
         (unless completed
           (setf (query-status query) :aborted
                 (query-machine query) nil
                 (query-frame query) nil)))))))

(defun prolog (query &optional bindings)
  "The solutions of the goal QUERY under the binding set BINDINGS, as a lazy
list of binding sets ((?variable . value) ...), NIL when there is none.  The
first solution is computed now, each further one when the lazy list is
asked for it (LAZY-CDR).  A solution binds the query's variables that it
gives a value, and keeps BINDINGS' other variables.  Predicates are found
by name, whatever package QUERY was read in.  A query that does not parse
signals a PROLOG-SYNTAX-ERROR, one calling an unknown predicate an
UNDEFINED-PREDICATE."
  (let ((running (start-query query bindings)))
    (lazy-list ()
      (multiple-value-bind (solution found) (next-solution running)
        (when found
          (cont solution))))))

(defun map-solutions (function query &optional bindings)
  "Call FUNCTION on the binding set of each solution of QUERY under
BINDINGS, one after the other, keeping none of them: unlike walking the lazy
list of PROLOG, this holds the memory of one solution however many there
are.  Returns the number of solutions."
  (let ((running (start-query query bindings))
        (count 0))
    (loop
      (multiple-value-bind (solution found) (next-solution running)
        (unless found
          (return count))
        (incf count)
        (funcall function solution)))))

(defmacro do-solutions ((bindings query &optional initial-bindings) &body body)
  "Run BODY with BINDINGS bound to the binding set of each solution of QUERY
under INITIAL-BINDINGS in turn, keeping none of them (see MAP-SOLUTIONS).
Returns the number of solutions."
  `(map-solutions (lambda (,bindings) ,@body) ,query ,initial-bindings))
