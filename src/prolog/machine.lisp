;;;; The abstract machine that runs compiled clauses: logic variables, trail, choicepoints, the run loop.

(in-package #:cram-xform.prolog)

;;; How a query runs.  Clauses are compiled (compiler.lisp) to closures:
;;; entering a clause matches its head against the call's arguments and makes
;;; a frame, a vector holding the clause's variables; its body is a chain of
;;; goals, each a closure of the machine that either fails (returns NIL) or
;;; succeeds after setting the machine's next goal.  The machine's registers
;;; say where it is: the goal to run next, the frame it runs in, the cut
;;; barrier of the clause the goal belongs to, and the continuation, the
;;; chain of what to do once the current clause body is done.  A goal of NIL
;;; means the body is done; a continuation of NIL means the query is solved.
;;;
;;; Logic variables are bound in place and the bindings that must be undone
;;; on backtracking are recorded on the trail.  A choicepoint records the
;;; trail's height, the registers to go on with and how to produce its next
;;; alternative; backtracking undoes the trail down to the newest
;;; choicepoint's height and asks it to resume.  Only bindings of variables
;;; older than the newest choicepoint are trailed (a variable made after it
;;; is garbage once the machine backtracks to it), so a deterministic
;;; computation leaves no trail.  Everything a solution still needs is
;;; reachable from the registers, the choicepoints and the trail; what the
;;; search has left behind is garbage, so enumerating many solutions runs in
;;; the memory of one.

(defconstant +unbound+ '+unbound+
  "The value of a logic variable that is not bound.")

(defstruct (logic-variable (:constructor make-logic-variable (serial &optional name))
                           (:conc-name lvar-)
                           (:copier nil))
  "A Prolog variable of a running query.  SERIAL orders variables by their
creation, NAME is the query's ?symbol for the variables of the query itself.
VALUE-GROUND-P is true when VALUE is Lisp data a predicate written in Lisp
gave, which holds no logic variable, so that reading a solution need not walk it."
  (value +unbound+)
  (value-ground-p nil)
  (serial 0 :type fixnum :read-only t)
  (name nil :read-only t))

(defmethod print-object ((variable logic-variable) stream)
  (print-unreadable-object (variable stream :type nil :identity nil)
    (format stream "~:[?G~;~:*~a~]~d~@[ = ~s~]"
            (lvar-name variable) (lvar-serial variable)
            (unless (eq (lvar-value variable) +unbound+) (lvar-value variable)))))

(declaim (inline deref unbound-variable-p term-cdr))

(defun deref (term)
  "TERM with bound logic variables followed to what they are bound to."
  (loop while (and (logic-variable-p term) (not (eq (lvar-value term) +unbound+)))
        do (setf term (lvar-value term)))
  term)

(defun unbound-variable-p (term)
  "True when TERM is, or is bound to, a logic variable that is not bound."
  (logic-variable-p (deref term)))

(defun term-cdr (cons)
  "The cdr of the term CONS, forcing it when CONS is part of a lazy list."
  (lazy-cdr cons))

(defstruct (continuation (:constructor make-continuation (goal frame cut-barrier next))
                         (:copier nil))
  "What to do after a clause body is done: run GOAL in FRAME, with the cut
barrier CUT-BARRIER, then go on with NEXT."
  (goal nil :type (or null function) :read-only t)
  (frame #() :type simple-vector :read-only t)
  (cut-barrier nil :read-only t)
  (next nil :read-only t))

(defstruct (choicepoint (:constructor make-choicepoint
                            (resume trail-mark serial previous continuation data extra))
                        (:copier nil))
  "An alternative left to try.  RESUME, a function of the machine and the
choicepoint, tries it after the trail has been undone to TRAIL-MARK: it
returns true when the machine can go on, after popping the choicepoint if
this was its last alternative.  SERIAL is the serial the next variable had
when the choicepoint was made.  CONTINUATION is the continuation to go on
with; DATA and EXTRA are RESUME's own."
  (resume #'identity :type function :read-only t)
  (trail-mark 0 :type fixnum :read-only t)
  (serial 0 :type fixnum :read-only t)
  (previous nil :read-only t)
  (continuation nil :read-only t)
  (data nil)
  (extra nil))

(defstruct (saved-choicepoint (:include choicepoint)
                              (:constructor make-saved-choicepoint
                                  (resume trail-mark serial previous continuation data extra
                                   goal frame cut-barrier))
                              (:copier nil))
  "A choicepoint that also records the GOAL, FRAME and CUT-BARRIER registers
to go on with."
  (goal nil :read-only t)
  (frame #() :type simple-vector :read-only t)
  (cut-barrier nil :read-only t))

(defstruct (machine (:constructor make-machine ())
                    (:copier nil))
  "The state of one running query: the registers (GOAL, FRAME, CUT-BARRIER,
CONTINUATION), the stack of CHOICEPOINTS (its newest, linked by PREVIOUS),
the TRAIL, the serials of variables (BOUNDARY is the newest choicepoint's,
below which a binding must be trailed), and ARGUMENT-VECTORS, reused for
calls of predicates defined in Lisp."
  (goal nil :type (or null function))
  (frame #() :type simple-vector)
  (cut-barrier nil)
  (continuation nil)
  (choicepoints nil)
  (boundary 0 :type fixnum)
  (next-serial 0 :type fixnum)
  (trail (make-array 64) :type simple-vector)
  (trail-top 0 :type fixnum)
  (argument-vectors (make-array 8 :initial-element nil) :type simple-vector))

(defun reusable-argument-vector (machine arity)
  "A vector of ARITY elements for the arguments of a call of a predicate
defined in Lisp, which reads its arguments at once and keeps no reference to
the vector: the same one each time for MACHINE and ARITY."
  (let ((vectors (machine-argument-vectors machine)))
    (if (< arity (length vectors))
        (or (svref vectors arity)
            (setf (svref vectors arity) (make-array arity)))
        (make-array arity))))

(defvar *machine* nil
  "The machine running the current goal, for predicates written in Lisp.")

(declaim (inline fresh-variable bind))

(defun fresh-variable (machine &optional name)
  "A new unbound logic variable of MACHINE."
  (make-logic-variable (prog1 (machine-next-serial machine)
                         (incf (machine-next-serial machine)))
                       name))

(defun grow-trail (machine)
  "Double the size of MACHINE's trail."
  (let* ((trail (machine-trail machine))
         (new-trail (make-array (* 2 (length trail)))))
    (replace new-trail trail)
    (setf (machine-trail machine) new-trail)))

(defun bind (machine variable value &optional ground-p)
  "Bind the unbound VARIABLE to VALUE, trailing the binding when VARIABLE is
older than MACHINE's newest choicepoint.  GROUND-P says VALUE holds no
logic variable."
  (setf (lvar-value variable) value
        (lvar-value-ground-p variable) ground-p)
  (when (< (lvar-serial variable) (machine-boundary machine))
    (when (= (machine-trail-top machine) (length (machine-trail machine)))
      (grow-trail machine))
    (setf (svref (machine-trail machine) (machine-trail-top machine)) variable)
    (incf (machine-trail-top machine)))
  t)

(defun undo-trail (machine mark)
  "Unbind the variables MACHINE trailed since the trail was MARK high."
  (let ((trail (machine-trail machine))
        (top (machine-trail-top machine)))
    (declare (fixnum top mark))
    (loop while (> top mark)
          do (decf top)
             (let ((variable (svref trail top)))
               (setf (lvar-value variable) +unbound+
                     (lvar-value-ground-p variable) nil
                     (svref trail top) 0)))
    (setf (machine-trail-top machine) top)))

(defun machine-unify (machine lhs rhs)
  "Unify the terms LHS and RHS in MACHINE, binding variables in place; true
when they unify.  Atoms unify when EQUAL.  On failure some bindings may have
been made: the machine undoes them when it backtracks."
  (loop
    (setf lhs (deref lhs) rhs (deref rhs))
    (cond ((eq lhs rhs) (return t))
          ((logic-variable-p lhs)
           (if (and (logic-variable-p rhs) (< (lvar-serial lhs) (lvar-serial rhs)))
               (return (bind machine rhs lhs))
               (return (bind machine lhs rhs))))
          ((logic-variable-p rhs) (return (bind machine rhs lhs)))
          ((consp lhs)
           (unless (and (consp rhs) (machine-unify machine (car lhs) (car rhs)))
             (return nil))
           (setf lhs (term-cdr lhs) rhs (term-cdr rhs)))
          ((consp rhs) (return nil))
          (t (return (equal lhs rhs))))))

(declaim (inline install-choicepoint))
(defun install-choicepoint (machine choicepoint)
  "Make CHOICEPOINT, just made, MACHINE's newest and return it."
  (setf (machine-choicepoints machine) choicepoint
        (machine-boundary machine) (choicepoint-serial choicepoint))
  choicepoint)

(defun unifiable-p (machine lhs rhs)
  "True when LHS and RHS unify, leaving no binding either way."
  (let ((mark (machine-trail-top machine))
        (boundary (machine-boundary machine)))
    ;; Trail every binding, also of variables newer than the newest
    ;; choicepoint, so that all of them can be undone.
    (setf (machine-boundary machine) most-positive-fixnum)
    (unwind-protect (machine-unify machine lhs rhs)
      (undo-trail machine mark)
      (setf (machine-boundary machine) boundary))))

(defun push-choicepoint (machine resume goal frame cut-barrier continuation data extra)
  "Push on MACHINE a choicepoint going on with the registers GOAL, FRAME,
CUT-BARRIER and CONTINUATION when RESUME resumes it, and return it."
  (install-choicepoint machine
                       (make-saved-choicepoint resume (machine-trail-top machine)
                                               (machine-next-serial machine)
                                               (machine-choicepoints machine)
                                               continuation data extra
                                               goal frame cut-barrier)))

(defun push-bare-choicepoint (machine resume continuation data extra)
  "Push on MACHINE a choicepoint that records only CONTINUATION, DATA and
EXTRA for RESUME, and return it."
  (install-choicepoint machine
                       (make-choicepoint resume (machine-trail-top machine)
                                         (machine-next-serial machine)
                                         (machine-choicepoints machine)
                                         continuation data extra)))

(defun cut-to (machine barrier)
  "Remove every choicepoint newer than BARRIER (a choicepoint, or NIL for
all of them)."
  (setf (machine-choicepoints machine) barrier
        (machine-boundary machine) (if barrier (choicepoint-serial barrier) 0)))

(defun pop-choicepoint (machine choicepoint)
  "Remove CHOICEPOINT, the newest one, from MACHINE."
  (cut-to machine (choicepoint-previous choicepoint)))

(defun reinstate-choicepoint (machine choicepoint)
  "Make CHOICEPOINT, whose previous choicepoint is MACHINE's newest, the
newest again."
  (setf (machine-choicepoints machine) choicepoint
        (machine-boundary machine) (choicepoint-serial choicepoint)))

(declaim (inline restore-registers))
(defun restore-registers (machine choicepoint)
  "Set MACHINE's registers to those CHOICEPOINT, a saved choicepoint, recorded."
  (setf (machine-goal machine) (saved-choicepoint-goal choicepoint)
        (machine-frame machine) (saved-choicepoint-frame choicepoint)
        (machine-cut-barrier machine) (saved-choicepoint-cut-barrier choicepoint)
        (machine-continuation machine) (choicepoint-continuation choicepoint)))

(defun backtrack (machine)
  "Go back to the newest choicepoint and resume it, again and again until an
alternative lets the machine go on (true) or no choicepoint is left (NIL:
the query has no more solutions).  A choicepoint's RESUME pops it when it
tries its last alternative, so an alternative that fails at once leads to
the next one of the same choicepoint, or to an older choicepoint."
  (loop
    (let ((choicepoint (machine-choicepoints machine)))
      (unless choicepoint
        (return nil))
      (undo-trail machine (choicepoint-trail-mark choicepoint))
      (when (funcall (choicepoint-resume choicepoint) machine choicepoint)
        (return t)))))

(defun run (machine)
  "Run MACHINE from its registers until the query is solved (true) or has no
more solutions (NIL)."
  (loop
    (let ((goal (machine-goal machine)))
      (if goal
          (unless (funcall goal machine)
            (unless (backtrack machine)
              (return nil)))
          (let ((continuation (machine-continuation machine)))
            (unless continuation
              (return t))
            (setf (machine-goal machine) (continuation-goal continuation)
                  (machine-frame machine) (continuation-frame continuation)
                  (machine-cut-barrier machine) (continuation-cut-barrier continuation)
                  (machine-continuation machine) (continuation-next continuation)))))))

(defun resume-restoring (machine choicepoint)
  "Resume CHOICEPOINT, whose only alternative is to go on with the registers
it recorded."
  (pop-choicepoint machine choicepoint)
  (restore-registers machine choicepoint)
  t)

(defun resume-failing (machine choicepoint)
  "Resume CHOICEPOINT, which only marks a place to cut to: it has no
alternative."
  (pop-choicepoint machine choicepoint)
  nil)

;;; Predicates written in Lisp produce their solutions through a generator,
;;; a function of no arguments that makes the bindings of the next solution
;;; and returns T, or :LAST when it knows this solution is its last, or NIL
;;; when it has no more.

(defun resume-generator (machine choicepoint)
  "Resume CHOICEPOINT by asking its generator for the next solution."
  (reinstate-choicepoint machine choicepoint)
  (let ((result (funcall (the function (choicepoint-data choicepoint)))))
    (cond ((null result) (pop-choicepoint machine choicepoint) nil)
          (t (when (eq result :last)
               (pop-choicepoint machine choicepoint))
             (restore-registers machine choicepoint)
             t))))

(defun start-generator (machine generator next)
  "Run GENERATOR, the solutions of a goal whose successor is NEXT: leave a
choicepoint for its further solutions and go on with NEXT, or fail."
  (let ((choicepoint (push-choicepoint machine #'resume-generator next
                                       (machine-frame machine)
                                       (machine-cut-barrier machine)
                                       (machine-continuation machine)
                                       generator nil)))
    (let ((result (funcall (the function generator))))
      (cond ((null result) (pop-choicepoint machine choicepoint) nil)
            (t (when (eq result :last)
                 (pop-choicepoint machine choicepoint))
               (setf (machine-goal machine) next)
               t)))))
