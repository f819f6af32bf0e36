;;;; The compiler from clauses, queries and goals to closures the machine runs, with the control constructs.

(in-package #:cram-xform.prolog)

;;; A clause (<- head goal ...) compiles to a function that matches the head
;;; against a call's arguments and a chain of goal closures for its body.
;;; The clause's variables live in a frame, a simple-vector; a variable that
;;; occurs only once is anonymous and gets no slot.  Head arguments compile
;;; to matchers, which take the first occurrence of a variable by storing the
;;; argument in its slot (no unification, no new variable) and unify the
;;; later ones; when a compound head argument meets an unbound variable, its
;;; builder makes the term instead.  The variables that first occur in the
;;; body are made when the clause is entered, so that a frame never changes
;;; once its body runs, except for the slots where constructs such as not,
;;; -> and findall keep the choicepoint they cut back to.
;;;
;;; A goal closure takes the machine; it fails by returning NIL, or sets the
;;; machine's next goal and returns true.  The compiler knows each goal's
;;; successor, NEXT (NIL: the body ends), and where a cut in it cuts to, CUT:
;;; NIL for the clause's own cut barrier, or the slot of the enclosing
;;; construct's choicepoint (cut is local to the condition of ->, to not,
;;; findall and call).  Queries and goals called at run time (call/N)
;;; compile the same way; inside them, logic variables are constants.

(defstruct (compilation (:constructor make-compilation (context mode)) (:copier nil))
  "The state of compiling one clause, query or called goal.  CONTEXT is its
source, for messages; MODE is :clause, :query or :call.  SLOTS maps the
variables given a slot to it, OCCURRENCES counts each variable's
occurrences, SEEN lists the head variables already matched."
  context mode
  (slots '())
  (slot-count 0 :type fixnum)
  (occurrences '())
  (seen '()))

(defun signal-syntax-error (compilation form reason &rest arguments)
  "Signal that FORM, in what COMPILATION compiles, does not parse, because of
REASON (a format control taking ARGUMENTS)."
  (error 'prolog-syntax-error :form form
                              :context (and compilation (compilation-context compilation))
                              :reason (apply #'format nil reason arguments)))

(defun named-variable-p (term)
  "True when TERM is a ?variable other than ?_."
  (and (is-var term) (not (is-unnamed-var term))))

(defun map-source-spine (function term)
  "Call FUNCTION on each element of the list TERM and on the atom ending it
when it is dotted, walking the list in a loop (not into a lazy tail ending it)."
  (loop
    (funcall function (car term))
    (let ((rest (cdr term)))
      (cond ((or (null rest) (lazy-tail-p rest)) (return))
            ((consp rest) (setf term rest))
            (t (funcall function rest) (return))))))

(defun pattern-has-variables-p (term)
  "True when the source term TERM contains a ?variable (?_ included)."
  (cond ((is-var term) t)
        ((consp term)
         (map-source-spine (lambda (part)
                             (when (pattern-has-variables-p part)
                               (return-from pattern-has-variables-p t)))
                           term)
         nil)
        (t nil)))

(defun count-variables (compilation term)
  "Count the occurrences of the named variables of TERM."
  (cond ((named-variable-p term)
         (let ((entry (assoc term (compilation-occurrences compilation))))
           (if entry
               (incf (cdr entry))
               (push (cons term 1) (compilation-occurrences compilation)))))
        ((consp term)
         (map-source-spine (lambda (part) (count-variables compilation part)) term))))

(defun allocate-slot (compilation)
  "A new slot of COMPILATION's frame."
  (prog1 (compilation-slot-count compilation)
    (incf (compilation-slot-count compilation))))

(defun assign-variable-slots (compilation term every-variable)
  "Give a slot, in the order they occur in TERM, to its variables that have
none yet: to all of them when EVERY-VARIABLE, else to those occurring more
than once in what is compiled."
  (cond ((named-variable-p term)
         (unless (or (assoc term (compilation-slots compilation))
                     (and (not every-variable)
                          (< (cdr (assoc term (compilation-occurrences compilation))) 2)))
           (push (cons term (allocate-slot compilation)) (compilation-slots compilation))))
        ((consp term)
         (map-source-spine (lambda (part) (assign-variable-slots compilation part every-variable))
                           term))))

(defun variable-slot (compilation variable)
  "The slot of VARIABLE, or NIL when it is anonymous."
  (cdr (assoc variable (compilation-slots compilation))))

;;; Terms.  A builder is a function of the machine and the frame returning
;;; the term; a matcher is a function of the machine, the frame and a term
;;; returning true when the term matches.

(defun match-anything (machine frame term)
  "The matcher of an anonymous variable."
  (declare (ignore machine frame term))
  t)

(defun build-fresh-variable (machine frame)
  "The builder of an anonymous variable: a new variable each time."
  (declare (ignore frame))
  (fresh-variable machine))

(defun constant-builder (constant)
  "The builder of the term CONSTANT."
  (lambda (machine frame)
    (declare (ignore machine frame))
    constant))

(defun atom-matcher (atom)
  "The matcher of the atom ATOM in a head."
  (lambda (machine frame term)
    (declare (ignore frame))
    (let ((term (deref term)))
      (if (logic-variable-p term)
          (bind machine term atom)
          (and (not (consp term)) (equal atom term))))))

(defun compile-term-builder (compilation term)
  "The builder of TERM in a body, where every variable with a slot is already
in the frame."
  (cond ((is-var term)
         (let ((slot (variable-slot compilation term)))
           (if slot
               (lambda (machine frame)
                 (declare (ignore machine) (simple-vector frame))
                 (svref frame slot))
               #'build-fresh-variable)))
        ((and (consp term) (pattern-has-variables-p term))
         ;; A list builder: the element builders in a vector and one for
         ;; the list's end, so that building a long list nests no calls.
         (let ((elements '())
               (end nil))
           (map-source-spine (lambda (part) (push part elements)) term)
           (let ((last-cell (last term)))
             (unless (or (null (cdr last-cell)) (lazy-tail-p (cdr last-cell)))
               (setf end (pop elements))))
           (let ((element-builders (map 'simple-vector
                                        (lambda (element) (compile-term-builder compilation element))
                                        (reverse elements)))
                 (end-builder (if end
                                  (compile-term-builder compilation end)
                                  (constant-builder (cdr (last term))))))
             (declare (function end-builder))
             (lambda (machine frame)
               (let ((list (funcall end-builder machine frame)))
                 (loop for index from (1- (length element-builders)) downto 0
                       do (push (funcall (the function (svref element-builders index)) machine frame)
                                list))
                 list)))))
        (t (constant-builder term))))

(defun compile-head-argument (compilation pattern)
  "The matcher and the builder of PATTERN in a clause head, the first
occurrence of each variable taking the term it meets."
  (cond ((is-var pattern)
         (let ((slot (variable-slot compilation pattern)))
           (cond ((null slot) (values #'match-anything #'build-fresh-variable))
                 ((member pattern (compilation-seen compilation))
                  (values (lambda (machine frame term)
                            (declare (simple-vector frame))
                            (machine-unify machine (svref frame slot) term))
                          (lambda (machine frame)
                            (declare (ignore machine) (simple-vector frame))
                            (svref frame slot))))
                 (t
                  (push pattern (compilation-seen compilation))
                  (values (lambda (machine frame term)
                            (declare (ignore machine) (simple-vector frame))
                            (setf (svref frame slot) (deref term))
                            t)
                          (lambda (machine frame)
                            (declare (simple-vector frame))
                            (setf (svref frame slot) (fresh-variable machine))))))))
        ((not (consp pattern)) (values (atom-matcher pattern) (constant-builder pattern)))
        ((not (pattern-has-variables-p pattern))
         (values (lambda (machine frame term)
                   (declare (ignore frame))
                   (machine-unify machine pattern term))
                 (constant-builder pattern)))
        (t
         (multiple-value-bind (head-matcher head-builder)
             (compile-head-argument compilation (car pattern))
           (multiple-value-bind (tail-matcher tail-builder)
               (compile-head-argument compilation (cdr pattern))
             (declare (function head-matcher head-builder tail-matcher tail-builder))
             (let ((builder (lambda (machine frame)
                              (cons (funcall head-builder machine frame)
                                    (funcall tail-builder machine frame)))))
               (values (lambda (machine frame term)
                         (let ((term (deref term)))
                           (cond ((consp term)
                                  (and (funcall head-matcher machine frame (car term))
                                       (funcall tail-matcher machine frame (term-cdr term))))
                                 ((logic-variable-p term)
                                  (bind machine term (funcall builder machine frame)))
                                 (t nil))))
                       builder)))))))

;;; Goals.

(defvar *control-constructs* (make-hash-table :test 'equal)
  "The compilers of the control constructs and built-ins compiled inline, by
name.  Each takes the compilation, the goal, its successor and its cut.")

(defun control-construct-p (functor)
  "True when FUNCTOR names a control construct or inline built-in."
  (nth-value 1 (gethash (symbol-name functor) *control-constructs*)))

(defmacro define-control-construct (names (compilation goal next cut) &body body)
  "Define how the goals named by NAMES (strings) compile: BODY returns the
goal closure (or NEXT) for GOAL in COMPILATION, whose successor is NEXT and
whose cut cuts to CUT."
  `(let ((compiler (lambda (,compilation ,goal ,next ,cut)
                     (declare (ignorable ,compilation ,goal ,next ,cut))
                     ,@body)))
     (dolist (name ',names)
       (setf (gethash name *control-constructs*) compiler))))

(defun fail-goal (machine)
  "The goal that always fails."
  (declare (ignore machine))
  nil)

(defun arity-description (minimum maximum)
  "How many arguments something taking MINIMUM to MAXIMUM (NIL: any number
of) arguments takes, in words."
  (cond ((null maximum) (format nil "~d or more" minimum))
        ((= minimum maximum) (format nil "~d" minimum))
        ((= (1+ minimum) maximum) (format nil "~d or ~d" minimum maximum))
        (t (format nil "~d to ~d" minimum maximum))))

(defun check-construct-arity (compilation goal minimum maximum)
  "Signal a syntax error unless GOAL has between MINIMUM and MAXIMUM arguments."
  (let ((arity (length (rest goal))))
    (unless (and (<= minimum arity) (or (null maximum) (<= arity maximum)))
      (signal-syntax-error compilation goal "~(~a~) takes ~a argument~p, not ~d"
                           (first goal) (arity-description minimum maximum)
                           (or maximum 2) arity))))

(defun compile-goal (compilation goal next cut)
  "The goal closure for GOAL (or NEXT itself when GOAL does nothing)."
  (let ((goal (deref goal)))
    (cond ((logic-variable-p goal)
           (error 'prolog-instantiation-error :goal (compilation-context compilation)
                                              :what "a goal to call"))
          ((is-var goal) (compile-goal compilation (list 'call goal) next cut))
          ((and goal (symbolp goal)) (compile-goal compilation (list goal) next cut))
          ((not (and (consp goal) (alexandria:proper-list-p goal)))
           (signal-syntax-error compilation goal "a goal must be a list (functor argument ...)"))
          ((not (and (car goal) (symbolp (car goal)) (not (is-var (car goal)))))
           (signal-syntax-error compilation goal "the functor of a goal must be a symbol"))
          (t
           (let ((construct (gethash (symbol-name (car goal)) *control-constructs*)))
             (if construct
                 (funcall construct compilation goal next cut)
                 (compile-call compilation goal next)))))))

(defun compile-conjunction (compilation goals next cut)
  "The chain of GOALS, one after the other, then NEXT."
  (let ((chain next))
    (dolist (goal (reverse goals) chain)
      (setf chain (compile-goal compilation goal chain cut)))))

(defun goal-predicate (compilation goal)
  "The predicate GOAL calls.  A clause may call a predicate defined later; a
query or a goal called at run time may not."
  (let ((functor (car goal)))
    (if (eq (compilation-mode compilation) :clause)
        (ensure-predicate functor)
        (let ((predicate (find-predicate functor)))
          (unless (and predicate (predicate-defined-p predicate))
            (error 'undefined-predicate :name (symbol-name functor)
                                        :arity (length (rest goal))
                                        :goal goal))
          predicate))))

(defvar *call-recorder* nil
  "NIL, or a function that compiling a call calls with the predicate, the
number of arguments and the goal, for `check-query'.")

(defun compile-call (compilation goal next)
  "The goal closure calling the predicate of GOAL."
  (let* ((predicate (goal-predicate compilation goal))
         (builders (map 'simple-vector (lambda (argument) (compile-term-builder compilation argument))
                        (rest goal)))
         (arity (length builders)))
    (when *call-recorder*
      (funcall *call-recorder* predicate arity goal))
    (lambda (machine)
      (let ((frame (machine-frame machine))
            ;; Clauses keep the vector (in the choicepoint of their
            ;; alternatives); predicates defined in Lisp do not.
            (arguments (if (eq (predicate-kind predicate) :lisp)
                           (reusable-argument-vector machine arity)
                           (make-array arity))))
        (dotimes (index arity)
          (setf (svref arguments index)
                (funcall (the function (svref builders index)) machine frame)))
        (call-predicate machine predicate arguments next)))))

(define-control-construct ("AND") (compilation goal next cut)
  (compile-conjunction compilation (rest goal) next cut))

(defun resume-branches (machine choicepoint)
  "Resume CHOICEPOINT by running the next branch of a disjunction."
  (let ((remaining (choicepoint-data choicepoint)))
    (if (rest remaining)
        (setf (choicepoint-data choicepoint) (rest remaining))
        (pop-choicepoint machine choicepoint))
    (restore-registers machine choicepoint)
    (setf (machine-goal machine) (first remaining))
    t))

(define-control-construct ("OR") (compilation goal next cut)
  (let ((branches (mapcar (lambda (branch) (compile-goal compilation branch next cut))
                          (rest goal))))
    (cond ((null branches) #'fail-goal)
          ((null (rest branches)) (first branches))
          (t (let ((first-branch (first branches))
                   (other-branches (rest branches)))
               (lambda (machine)
                 (push-choicepoint machine #'resume-branches nil (machine-frame machine)
                                   (machine-cut-barrier machine) (machine-continuation machine)
                                   other-branches nil)
                 (setf (machine-goal machine) first-branch)
                 t))))))

(defun push-construct-choicepoint (machine slot resume goal data extra)
  "Push the choicepoint of a construct, going on with GOAL when resumed, and
keep it in the frame's SLOT."
  (let ((frame (machine-frame machine)))
    (setf (svref frame slot)
          (push-choicepoint machine resume goal frame (machine-cut-barrier machine)
                            (machine-continuation machine) data extra))))

(defun cut-below-construct (machine slot)
  "Remove the choicepoint of the construct kept in SLOT and all newer ones."
  (cut-to machine (choicepoint-previous (svref (machine-frame machine) slot))))

(defun unification-goal-p (goal)
  "True when GOAL is a well-formed (== lhs rhs)."
  (and (consp goal) (symbolp (car goal)) (car goal) (string= (symbol-name (car goal)) "==")
       (alexandria:proper-list-p goal) (= (length goal) 3)))

(define-control-construct ("NOT") (compilation goal next cut)
  (check-construct-arity compilation goal 1 1)
  (if (unification-goal-p (deref (second goal)))
      (compile-not-unifiable compilation (deref (second goal)) next)
      (compile-negation compilation goal next)))

(defun compile-not-unifiable (compilation goal next)
  "The goal closure of (not (== lhs rhs)), GOAL being the (== lhs rhs): a
test, without the choicepoint a negation needs."
  (let ((lhs (compile-term-builder compilation (second goal)))
        (rhs (compile-term-builder compilation (third goal))))
    (declare (function lhs rhs))
    (lambda (machine)
      (let ((frame (machine-frame machine)))
        (unless (unifiable-p machine (funcall lhs machine frame) (funcall rhs machine frame))
          (setf (machine-goal machine) next)
          t)))))

(defun compile-negation (compilation goal next)
  "The goal closure of the negation GOAL, (not inner): fail when the inner
goal has a solution."
  (let* ((slot (allocate-slot compilation))
         (succeeded (lambda (machine)
                      (cut-below-construct machine slot)
                      nil))
         (inner (compile-goal compilation (second goal) succeeded slot)))
    (lambda (machine)
      (push-construct-choicepoint machine slot #'resume-restoring next nil nil)
      (setf (machine-goal machine) inner)
      t)))

(define-control-construct ("->") (compilation goal next cut)
  (check-construct-arity compilation goal 2 3)
  (let* ((slot (allocate-slot compilation))
         (then (compile-goal compilation (third goal) next cut))
         (else-p (= (length goal) 4))
         (else (when else-p (compile-goal compilation (fourth goal) next cut)))
         (commit (lambda (machine)
                   (cut-below-construct machine slot)
                   (setf (machine-goal machine) then)
                   t))
         (condition (compile-goal compilation (second goal) commit slot)))
    (lambda (machine)
      (push-construct-choicepoint machine slot (if else-p #'resume-restoring #'resume-failing)
                                  else nil nil)
      (setf (machine-goal machine) condition)
      t)))

(define-control-construct ("ONCE") (compilation goal next cut)
  (check-construct-arity compilation goal 1 1)
  (compile-goal compilation (list '-> (second goal) '(true)) next cut))

(define-control-construct ("FORALL") (compilation goal next cut)
  (check-construct-arity compilation goal 2 2)
  (compile-goal compilation `(not (and ,(second goal) (not ,(third goal)))) next cut))

(define-control-construct ("^") (compilation goal next cut)
  (check-construct-arity compilation goal 2 2)
  (compile-goal compilation (third goal) next cut))

(define-control-construct ("TRUE") (compilation goal next cut)
  (check-construct-arity compilation goal 0 0)
  next)

(define-control-construct ("FAIL" "FALSE") (compilation goal next cut)
  (check-construct-arity compilation goal 0 0)
  #'fail-goal)

(define-control-construct ("CUT" "!") (compilation goal next cut)
  (check-construct-arity compilation goal 0 0)
  (if cut
      (lambda (machine)
        (cut-to machine (svref (machine-frame machine) cut))
        (setf (machine-goal machine) next)
        t)
      (lambda (machine)
        (cut-to machine (machine-cut-barrier machine))
        (setf (machine-goal machine) next)
        t)))

(define-control-construct ("==") (compilation goal next cut)
  (check-construct-arity compilation goal 2 2)
  (let ((lhs (compile-term-builder compilation (second goal)))
        (rhs (compile-term-builder compilation (third goal))))
    (declare (function lhs rhs))
    (lambda (machine)
      (let ((frame (machine-frame machine)))
        (when (machine-unify machine (funcall lhs machine frame) (funcall rhs machine frame))
          (setf (machine-goal machine) next)
          t)))))

(define-control-construct ("BOUND") (compilation goal next cut)
  (check-construct-arity compilation goal 1 1)
  (let ((term (compile-term-builder compilation (second goal))))
    (declare (function term))
    (lambda (machine)
      (unless (unbound-variable-p (funcall term machine (machine-frame machine)))
        (setf (machine-goal machine) next)
        t))))

(define-control-construct ("GROUND") (compilation goal next cut)
  (check-construct-arity compilation goal 1 1)
  (let ((term (compile-term-builder compilation (second goal))))
    (declare (function term))
    (lambda (machine)
      (when (ground-term-p (funcall term machine (machine-frame machine)))
        (setf (machine-goal machine) next)
        t))))

(defun resume-findall (machine choicepoint)
  "Resume the choicepoint of a findall, reached once its goal has no more
solutions: unify the result with the collected templates and go on."
  (pop-choicepoint machine choicepoint)
  (restore-registers machine choicepoint)
  (machine-unify machine
                 (funcall (the function (choicepoint-extra choicepoint))
                          machine (saved-choicepoint-frame choicepoint))
                 (nreverse (choicepoint-data choicepoint))))

(define-control-construct ("FINDALL") (compilation goal next cut)
  (check-construct-arity compilation goal 3 3)
  (let* ((slot (allocate-slot compilation))
         (template (compile-term-builder compilation (second goal)))
         (result (compile-term-builder compilation (fourth goal)))
         (collect (lambda (machine)
                    (let ((choicepoint (svref (machine-frame machine) slot)))
                      (push (copy-term-fresh machine (funcall (the function template)
                                                              machine (machine-frame machine)))
                            (choicepoint-data choicepoint))
                      nil)))
         (inner (compile-goal compilation (third goal) collect slot)))
    (lambda (machine)
      (push-construct-choicepoint machine slot #'resume-findall next '() result)
      (setf (machine-goal machine) inner)
      t)))

;;; Calling Lisp.

(defun lisp-function (term goal)
  "The function TERM (a function, or a symbol naming one) designates, for GOAL."
  (let ((term (deref term)))
    (cond ((functionp term) term)
          ((logic-variable-p term)
           (error 'prolog-instantiation-error :goal goal :what "the function to call"))
          ((and (symbolp term) (fboundp term)
                (not (macro-function term)) (not (special-operator-p term)))
           (fdefinition term))
          (t (error 'prolog-syntax-error :form term :context goal
                                         :reason "not the name of a Lisp function")))))

(define-control-construct ("LISP-FUN") (compilation goal next cut)
  (check-construct-arity compilation goal 2 nil)
  (let ((function (compile-term-builder compilation (second goal)))
        (arguments (mapcar (lambda (argument) (compile-term-builder compilation argument))
                           (butlast (cddr goal))))
        (result (compile-term-builder compilation (car (last goal)))))
    (declare (function function result))
    (lambda (machine)
      (let* ((frame (machine-frame machine))
             (map (make-variable-map))
             (value (apply (lisp-function (funcall function machine frame) goal)
                           (mapcar (lambda (argument)
                                     (export-term (funcall (the function argument) machine frame) map))
                                   arguments))))
        (when (machine-unify machine (funcall result machine frame)
                             (import-term machine value map))
          (setf (machine-goal machine) next)
          t)))))

(define-control-construct ("LISP-PRED") (compilation goal next cut)
  (check-construct-arity compilation goal 1 nil)
  (let ((function (compile-term-builder compilation (second goal)))
        (arguments (mapcar (lambda (argument) (compile-term-builder compilation argument))
                           (cddr goal))))
    (declare (function function))
    (lambda (machine)
      (let* ((frame (machine-frame machine))
             (map (make-variable-map)))
        (when (apply (lisp-function (funcall function machine frame) goal)
                     (mapcar (lambda (argument)
                               (export-term (funcall (the function argument) machine frame) map))
                             arguments))
          (setf (machine-goal machine) next)
          t)))))

;;; Goals known only at run time: call/N, and queries.

(defstruct (compiled-goal (:constructor make-compiled-goal (goal slot-count variables))
                          (:copier nil))
  "A compiled query or called goal: its first GOAL, the SLOT-COUNT of its
frame, and its VARIABLES, ((?symbol . slot) ...) in the order they occur,
whose slots are the first ones."
  goal
  (slot-count 0 :type fixnum)
  (variables '()))

(defun compile-goal-term (term mode)
  "Compile TERM, a goal, as a query (MODE :query, every variable kept) or as
a goal called at run time (MODE :call)."
  (let ((compilation (make-compilation term mode)))
    (count-variables compilation term)
    (assign-variable-slots compilation term (eq mode :query))
    (let* ((variables (reverse (compilation-slots compilation)))
           (goal (compile-goal compilation term nil nil)))
      (make-compiled-goal goal (compilation-slot-count compilation) variables))))

(defvar *empty-frame* (vector)
  "The frame of clauses, queries and goals that have no variables.")

(defun make-frame (slot-count)
  "A new frame of SLOT-COUNT slots."
  (if (zerop slot-count) *empty-frame* (make-array slot-count :initial-element nil)))

(defun call-term (machine term next)
  "Run the goal TERM, known only now, as if it were the body of a clause
called from a goal whose successor is NEXT: a cut inside it is local."
  (let* ((compiled (compile-goal-term term :call))
         (frame (make-frame (compiled-goal-slot-count compiled))))
    (loop for (symbol . slot) in (compiled-goal-variables compiled)
          do (setf (svref frame slot) (fresh-variable machine symbol)))
    (setf (machine-continuation machine)
          (if next
              (make-continuation next (machine-frame machine) (machine-cut-barrier machine)
                                 (machine-continuation machine))
              (machine-continuation machine))
          (machine-cut-barrier machine) (machine-choicepoints machine)
          (machine-frame machine) frame
          (machine-goal machine) (compiled-goal-goal compiled))
    t))

(defun add-goal-arguments (goal arguments source)
  "GOAL, a goal term, with ARGUMENTS added after its own, for call/N in SOURCE."
  (cond ((logic-variable-p goal)
         (error 'prolog-instantiation-error :goal source :what "the goal to call"))
        ((and goal (symbolp goal) (not (is-var goal))) (cons goal arguments))
        ((and (consp goal) (alexandria:proper-list-p goal)) (append goal arguments))
        (t (error 'prolog-syntax-error :form goal :context source
                                       :reason "call/N needs a goal to add arguments to"))))

(define-control-construct ("CALL") (compilation goal next cut)
  (check-construct-arity compilation goal 1 nil)
  (let ((called (compile-term-builder compilation (second goal)))
        (arguments (mapcar (lambda (argument) (compile-term-builder compilation argument))
                           (cddr goal))))
    (declare (function called))
    (lambda (machine)
      (let* ((frame (machine-frame machine))
             (term (resolved-term (funcall called machine frame))))
        (call-term machine
                   (if arguments
                       (add-goal-arguments term
                                           (mapcar (lambda (argument)
                                                     (funcall (the function argument) machine frame))
                                                   arguments)
                                           goal)
                       term)
                   next)))))

;;; Clauses.

(defun clause-enter-function (matchers rest-matcher slot-count head-slot-count variable-names)
  "The function entering a clause: match the arguments with MATCHERS (and
the arguments after them with REST-MATCHER), then make the variables of the
slots from HEAD-SLOT-COUNT on, named by the vector VARIABLE-NAMES."
  (declare (simple-vector matchers variable-names) (fixnum slot-count head-slot-count))
  (let ((arity (length matchers)))
    (lambda (machine arguments)
      (declare (simple-vector arguments))
      (let ((frame (make-frame slot-count)))
        (when (and (loop for index below arity
                         always (funcall (the function (svref matchers index))
                                         machine frame (svref arguments index)))
                   (or (null rest-matcher)
                       (funcall (the function rest-matcher) machine frame
                                (coerce (subseq arguments arity) 'list))))
          (loop for name across variable-names
                for slot from head-slot-count
                do (setf (svref frame slot) (fresh-variable machine name)))
          frame)))))

(defun compile-clause (head body group)
  "Compile the clause (<- HEAD . BODY) of the fact group GROUP."
  (let ((compilation (make-compilation (list* '<- head body) :clause)))
    (unless (and (consp head) (car head) (symbolp (car head)) (not (is-var (car head))))
      (signal-syntax-error compilation head "a clause head must be a list (functor argument ...)"))
    (unless (alexandria:proper-list-p body)
      (signal-syntax-error compilation body "a clause body must be a list of goals"))
    (let* ((arguments (loop for tail on (rest head) while (consp tail) collect (car tail)))
           (rest (cdr (last head))))
      (when (and rest (not (is-var rest)))
        (signal-syntax-error compilation head "a dotted clause head must end in a variable"))
      (count-variables compilation head)
      (count-variables compilation body)
      (assign-variable-slots compilation head nil)
      (let ((head-slot-count (compilation-slot-count compilation)))
        (assign-variable-slots compilation body nil)
        (let* ((variable-slot-count (compilation-slot-count compilation))
               (matchers (map 'simple-vector
                              (lambda (argument) (values (compile-head-argument compilation argument)))
                              arguments))
               (rest-matcher (when rest (values (compile-head-argument compilation rest))))
               (goal (compile-conjunction compilation body nil nil))
               (first-argument (first arguments)))
          (make-clause head body group (length arguments) (and rest t)
                       (cond ((or (null arguments) (is-var first-argument)) :variable)
                             ((consp first-argument) :cons)
                             (t :constant))
                       first-argument
                       (clause-enter-function
                        matchers rest-matcher (compilation-slot-count compilation) head-slot-count
                        (coerce (loop for slot from head-slot-count below variable-slot-count
                                      collect (car (rassoc slot (compilation-slots compilation))))
                                'simple-vector))
                       goal))))))
