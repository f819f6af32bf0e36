;;;; The common failures plans signal and handle (package common-fail), as CRAM's cram-common-failures.

(in-package #:cram-xform.common-failures)

;;; Every common failure carries a description and, where it has them, the
;;; object (a designator) and the pose it is about; the readers
;;; `failure-object' and `failure-pose' read them for any failure, and the
;;; CRAM readers (object-not-found-object, ...) for their own classes.

(define-condition common-failure (cpl:simple-plan-failure)
  ((description :initarg :description :initform nil :reader error-description)
   (object :initarg :object :initform nil :reader failure-object)
   (pose :initarg :pose :initform nil :reader failure-pose))
  (:default-initargs :format-control "" :format-arguments '())
  (:documentation "A failure of the common failure hierarchy.")
  (:report (lambda (condition stream)
             (format stream "~a~@[ (object ~a)~]~@[ (pose ~a)~]"
                     (or (error-description condition) (type-of condition))
                     (failure-object condition)
                     (failure-pose condition)))))

(setf (documentation 'error-description 'function)
      "What went wrong, in words, in the common failure CONDITION."
      (documentation 'failure-object 'function)
      "The object (designator) the common failure CONDITION is about, or NIL."
      (documentation 'failure-pose 'function)
      "The pose the common failure CONDITION is about, or NIL.")

(defmacro define-failure (name (parent) description &optional (documentation description) readers)
  "Define the failure NAME below PARENT, described by DESCRIPTION by default,
with the slot READERS, each (slot reader)."
  `(progn
     (define-condition ,name (,parent)
       ,(loop for (slot reader) in readers collect `(,slot :reader ,reader))
       (:default-initargs :description ,description)
       (:documentation ,documentation))
     ,@(loop for (slot reader) in readers
             collect `(setf (documentation ',reader 'function)
                            ,(format nil "The ~(~a~) the failure CONDITION (~(~a~)) is about."
                                     slot name)))
     ',name))

;;; Low-level failures: signalled by the process modules (projected robot).

(define-failure low-level-failure (common-failure)
  "Low-level failure happened"
  "A failure of a process module: the projected robot's perception, navigation,
manipulation or head.")

(define-failure perception-failure (low-level-failure)
  "Perception failed" "Perception failed.")

(define-failure object-not-found (perception-failure)
  "Object not found"
  "Perception did not see the object it looked for."
  ((object object-not-found-object)))

(define-failure navigation-failure (low-level-failure)
  "Navigation failed" "Navigation failed.")

(define-failure navigation-pose-unreachable (navigation-failure)
  "Navigation pose unreachable"
  "The base cannot stand at the goal pose (it would collide there, or the pose
is outside the map)."
  ((pose navigation-failure-pose-stamped)))

(define-failure navigation-pose-in-collision (navigation-pose-unreachable)
  "Navigation pose in collision"
  "The base would collide at the goal pose.")

(define-failure manipulation-failure (low-level-failure)
  "Manipulation failed" "An arm or gripper motion failed.")

(define-failure ik-failure (manipulation-failure)
  "No inverse kinematics solution"
  "No joint configuration of the arm reaches the tool goal pose."
  ((pose ik-failure-pose)))

(define-failure manipulation-goal-not-reached (manipulation-failure)
  "Manipulation goal not reached"
  "After the motion, the arm is not at its goal.")

(define-failure gripping-failed (manipulation-failure)
  "Gripping failed"
  "The gripper did not get hold of the object."
  ((object gripping-failed-object)))

(define-failure gripper-closed-completely (gripping-failed)
  "Gripper closed completely"
  "The gripper closed without an object between its fingers.")

(define-failure object-unstable (manipulation-failure)
  "Object unstable"
  "A placed object did not come to rest where it was put."
  ((object object-unstable-object)))

(define-failure looking-failure (low-level-failure)
  "Looking failed" "The head could not look at the target.")

(define-failure ptu-goal-unreachable (looking-failure)
  "Pan-tilt goal unreachable"
  "The target is outside the pan-tilt unit's joint limits."
  ((pose ptu-goal-unreachable-pose)))

;;; High-level failures: signalled by plans that give up.

(define-failure high-level-failure (common-failure)
  "High-level failure happened"
  "A failure of a plan that gave up, after its own failure handling.")

(define-failure object-nowhere-to-be-found (high-level-failure)
  "Object nowhere to be found"
  "Searching for the object failed at every location it tried."
  ((object object-nowhere-to-be-found-object)))

(define-failure object-unreachable (high-level-failure)
  "Object unreachable"
  "No base pose lets an arm reach the object."
  ((object object-unreachable-object)))

(define-failure object-unfetchable (high-level-failure)
  "Object unfetchable"
  "Fetching the object failed at every base pose and grasp tried."
  ((object object-unfetchable-object)))

(define-failure object-undeliverable (high-level-failure)
  "Object undeliverable"
  "Delivering the object failed at every base pose and placement tried."
  ((object object-undeliverable-object)))

(define-failure environment-unreachable (high-level-failure)
  "Environment unreachable"
  "The container to open or close cannot be reached.")

(define-failure environment-manipulation-impossible (high-level-failure)
  "Environment manipulation impossible"
  "Opening or closing the container failed.")

(define-failure searching-failed (high-level-failure)
  "Searching failed" "The searching plan gave up."
  ((object searching-failed-object)))

(define-failure fetching-failed (high-level-failure)
  "Fetching failed" "The fetching plan gave up."
  ((object fetching-failed-object)))

(define-failure delivering-failed (high-level-failure)
  "Delivering failed" "The delivering plan gave up."
  ((object delivering-failed-object)))

;;; Designators.

(define-condition designator-error (common-failure)
  ((designator :initarg :designator :initform nil :reader designator-error-designator))
  (:default-initargs :description "Designator cannot be resolved")
  (:documentation "A designator has no (further) solution, or cannot be
performed.  It is a plan failure, so that plans handle it like the others;
the designators layer signals it for `desig:reference' and
`desig:next-solution'.")
  (:report (lambda (condition stream)
             (format stream "~a~@[: ~a~]"
                     (error-description condition)
                     (designator-error-designator condition)))))

(setf (documentation 'designator-error-designator 'function)
      "The designator the designator error CONDITION is about.")

;;; CRAM's names for the same failures, for handling them (they are types,
;;; not classes: signal the classes above).

(defmacro define-failure-alias (alias failure)
  "Define ALIAS, CRAM's name, as the type of the failure FAILURE."
  `(deftype ,alias ()
     ,(format nil "CRAM's name for `~(~a~)', for handling it." failure)
     ',failure))

(define-failure-alias perception-low-level-failure perception-failure)
(define-failure-alias perception-object-not-found object-not-found)
(define-failure-alias object-not-found-object object-not-found)
(define-failure-alias navigation-low-level-failure navigation-failure)
(define-failure-alias manipulation-low-level-failure manipulation-failure)
(define-failure-alias manipulation-pose-unreachable ik-failure)
(define-failure-alias ptu-low-level-failure looking-failure)
