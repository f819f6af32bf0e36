;;;; Process modules: the border between plans and the robot, reached by performing motion designators.

(in-package #:cram-xform.robot)

;;; As in CRAM, a motion designator is grounded by the Prolog predicate
;;; desig:motion-grounding into a command, (command . arguments), and carried
;;; out by the process module the predicate matching-process-module names for
;;; it, if that module is running.  `with-projected-robot' runs the projected
;;; robot's modules, which carry out their commands in the projection world.
;;; exe:perform of a motion designator is a task tree node, so every motion is
;;; one; its module attaches a motion record to it (motion-records.lisp).

(defvar *projected-robot* nil
  "The btr robot object the running process modules move, NIL outside
`with-projected-robot'.")

(defun projected-robot ()
  "The robot the process modules move; an error outside `with-projected-robot'."
  (or *projected-robot*
      (error "There is no projected robot: motions run inside with-projected-robot.")))

(defstruct (process-module (:constructor make-process-module (name commands documentation)))
  "A process module: its NAME, the COMMANDS (function names) it carries out
and its DOCUMENTATION."
  (name nil :type symbol)
  (commands '() :type list)
  (documentation nil :type (or null string)))

(setf (documentation 'process-module-name 'function) "The name of the process module MODULE."
      (documentation 'process-module-commands 'function)
      "The commands (function names) the process module MODULE carries out."
      (documentation 'process-module-p 'function) "True for a `process-module'.")

(defvar *process-modules* '()
  "The defined process modules, the latest first.")

(defmacro def-process-module (name (&rest commands) &optional documentation)
  "Define the process module NAME, which carries out the motion commands
COMMANDS (names of functions taking the command's arguments), replacing any
of that name.  Which motion designators it takes is said by clauses of the
Prolog predicate (matching-process-module ?motion-designator NAME)."
  `(progn
     (setf *process-modules*
           (cons (make-process-module ',name ',commands ,documentation)
                 (remove ',name *process-modules* :key #'process-module-name)))
     ',name))

(defun find-process-module (name)
  "The process module NAME, or NIL."
  (find name *process-modules* :key #'process-module-name))

(defun process-module-names ()
  "The names of the defined process modules."
  (mapcar #'process-module-name *process-modules*))

(defvar *running-process-modules* '()
  "The names of the process modules that carry out motions in this thread.")

(defmacro with-process-modules-running ((&rest names) &body body)
  "Run BODY with the process modules NAMES (symbols, evaluated as a list) running."
  `(let ((*running-process-modules* (list ,@names)))
     ,@body))

(prolog:def-fact-group process-module-matching (matching-process-module)
  ;; No module of its own: each process module adds the clauses for its motions.
  (prolog:<- (matching-process-module ?motion-designator ?module)
    (fail)))

(defun matching-process-modules (designator)
  "The names of the process modules that take the motion DESIGNATOR."
  (remove-duplicates
   (mapcar (lambda (bindings) (cut:var-value '?module bindings))
           (cut:force-ll (prolog:prolog `(matching-process-module ,designator ?module))))))

(defun running-process-module (designator)
  "The running process module that takes the motion DESIGNATOR; a
`designator-error' when none does."
  (let* ((matching (matching-process-modules designator))
         (name (find-if (lambda (name) (member name *running-process-modules*)) matching)))
    (unless name
      (cpl:fail 'common-fail:designator-error
                :designator designator
                :description (if matching
                                 (format nil "No running process module takes the motion (~{~(~a~)~^, ~} would, but ~:[none is~;only ~:*~{~(~a~)~^, ~} are~] running)"
                                         matching *running-process-modules*)
                                 (format nil "No process module takes motions of type ~s"
                                         (desig:desig-prop-value designator :type)))))
    (find-process-module name)))

(defun run-process-module (module designator command)
  "Carry out COMMAND, (function-name . arguments), the grounding of the motion
DESIGNATOR, with the process MODULE."
  (destructuring-bind (function &rest arguments) command
    (unless (member function (process-module-commands module))
      (error "The process module ~(~a~) does not carry out ~s (the grounding of ~a); it carries out ~{~(~a~)~^, ~}."
             (process-module-name module) function designator (process-module-commands module)))
    (call-with-motion designator (desig:desig-prop-value designator :type)
                      (lambda () (apply function arguments)))))

(defmethod exe:generic-perform ((designator desig:motion-designator))
  (let ((command (desig:reference designator)))
    (run-process-module (running-process-module designator) designator command)))
