;;;; Location designators: resolved through registered generators (lazy streams of candidate poses) and validators.

(in-package #:cram-xform.designators)

;;; As in CRAM, a location designator is resolved in two steps.
;;;
;;; Generators propose solutions: each is a function of the designator
;;; returning a (lazy) list of candidate poses, NIL when the designator is
;;; not its kind.  Their lists are appended in the order of their
;;; priorities, the lowest first.
;;;
;;; Validators judge each candidate: a function of the designator and the
;;; candidate returning :accept, :reject, :maybe-reject or :unknown (anything
;;; else rejects).  A candidate is taken when no validator rejects it and
;;; either one accepts it or none says :maybe-reject.  They run in the order
;;; of their priorities, the lowest first, and stop at the first rejection,
;;; so cheap validators should come first.
;;;
;;; The solutions are the accepted candidates, as a lazy list: `reference'
;;; takes the first, `next-solution' walks on.  After
;;; `*location-generator-max-retries*' candidates in a row are rejected the
;;; list ends.
;;;
;;; Every generator and validator names the property keys it understands; a
;;; designator with a key none of them understands cannot be resolved and
;;; gets a `designator-error' naming those keys.
;;;
;;; The layers above add their own.  The robot layer, for instance, adds its
;;; reachability (IK) and visibility (rendering) checks of base poses as
;;; validators that run after the base collision validator (priority 50)
;;; and leave other locations alone:
;;;
;;;   (defun reachability-validator (designator pose)
;;;     (cond ((not (desig:desig-prop-value designator :reachable-for)) :unknown)
;;;           ((an-arm-reaches-the-target-from-p designator pose) :accept)
;;;           (t :reject)))
;;;   (desig:register-location-validator 'reachability-validator
;;;                                      'reachability-validator
;;;                                      :priority 60 :properties '(:arm))
;;;
;;; (:properties names the keys only it reads, here an optional (arm left)),
;;; and keeps `desig:*robot-name*' the name of its robot in the world.  A
;;; validator is looked up by name each time it runs, so redefining the
;;; function takes effect at once.

(defstruct (location-resolution-function
            (:constructor make-location-resolution-function
                (name function priority properties documentation)))
  "A registered location generator or validator: its NAME (a symbol), its
FUNCTION (a function or a symbol naming one), its PRIORITY (lower runs
first), the PROPERTIES (keywords) it understands and its DOCUMENTATION."
  (name nil :type symbol)
  (function nil :type (or symbol function))
  (priority 0 :type real)
  (properties '() :type list)
  (documentation nil :type (or null string)))

(defvar *location-generators* '()
  "The registered location generators, as location-resolution-functions.")

(defvar *location-validators* '()
  "The registered location validators, as location-resolution-functions.")

(defvar *disabled-location-generators* '()
  "The names of registered location generators not to use.")

(defvar *disabled-location-validators* '()
  "The names of registered location validators not to use (for instance to
measure how much one costs).")

(defparameter *location-generator-max-retries* 30
  "How many candidates in a row validators may reject before a location
designator's solutions end.")

(defun property-keywords (properties)
  "PROPERTIES (symbols) as keywords."
  (mapcar (lambda (property) (intern (symbol-name property) :keyword)) properties))

(defun register-location-resolution-function (registry name function priority properties
                                              documentation)
  "REGISTRY's list with the resolution function NAME in place of any of that name."
  (check-type name symbol)
  (check-type priority real)
  (cons (make-location-resolution-function name function priority
                                           (property-keywords properties) documentation)
        (remove name registry :key #'location-resolution-function-name)))

(defun register-location-generator (name function &key (priority 10) properties documentation)
  "Register FUNCTION (a function of a location designator returning a lazy
list of candidate poses, NIL when the designator is not its kind) as the
location generator NAME, replacing any of that name.  PROPERTIES lists the
property keys it understands (:pose, :on, ...); PRIORITY orders the
generators, lower first.  Returns NAME."
  (setf *location-generators*
        (register-location-resolution-function *location-generators* name function priority
                                               properties documentation))
  name)

(defun register-location-validator (name function &key (priority 10) properties documentation)
  "Register FUNCTION (a function of a location designator and a candidate
pose returning :accept, :reject, :maybe-reject or :unknown) as the location
validator NAME, replacing any of that name.  PROPERTIES lists the property
keys it understands beyond the generators' (for instance :arm); PRIORITY
orders the validators, lower first.  Returns NAME.  The robot layer
registers its reachability (IK) and visibility validators this way."
  (setf *location-validators*
        (register-location-resolution-function *location-validators* name function priority
                                               properties documentation))
  name)

(defun unregister-location-generator (name)
  "Remove the location generator NAME."
  (setf *location-generators*
        (remove name *location-generators* :key #'location-resolution-function-name))
  name)

(defun unregister-location-validator (name)
  "Remove the location validator NAME."
  (setf *location-validators*
        (remove name *location-validators* :key #'location-resolution-function-name))
  name)

(defun active-resolution-functions (registry disabled)
  "The resolution functions of REGISTRY not named in DISABLED, by priority."
  (stable-sort (remove-if (lambda (entry) (member (location-resolution-function-name entry) disabled))
                          registry)
               #'< :key #'location-resolution-function-priority))

(defun location-generators ()
  "The names of the location generators in use, in the order they run."
  (mapcar #'location-resolution-function-name
          (active-resolution-functions *location-generators* *disabled-location-generators*)))

(defun location-validators ()
  "The names of the location validators in use, in the order they run."
  (mapcar #'location-resolution-function-name
          (active-resolution-functions *location-validators* *disabled-location-validators*)))

(defun describe-location-resolvers (&optional (stream *standard-output*))
  "Print on STREAM the location generators and validators in use, in the
order they run, with their priorities, properties and documentation."
  (flet ((describe-entries (title registry disabled)
           (format stream "~&~a:~%" title)
           (dolist (entry (active-resolution-functions registry disabled))
             (format stream "  ~3d ~(~s~)~@[ ~(~s~)~]~@[~%      ~a~]~%"
                     (location-resolution-function-priority entry)
                     (location-resolution-function-name entry)
                     (location-resolution-function-properties entry)
                     (location-resolution-function-documentation entry)))))
    (describe-entries "Location generators" *location-generators* *disabled-location-generators*)
    (describe-entries "Location validators" *location-validators* *disabled-location-validators*))
  (values))

;;; The designator

(defclass location-designator (designator)
  ((solutions :initform nil :reader location-solutions
              :documentation "The lazy list of accepted solutions, from the
current one on, once the designator is referenced."))
  (:documentation "A designator of a location, as (a location (pose ?pose))."))

(register-designator-class :location 'location-designator)

(defun understood-location-properties (generators validators)
  "The property keys GENERATORS and VALIDATORS understand."
  (remove-duplicates (append (mapcan (lambda (entry)
                                       (copy-list (location-resolution-function-properties entry)))
                                     generators)
                             (mapcan (lambda (entry)
                                       (copy-list (location-resolution-function-properties entry)))
                                     validators))))

(defun location-designator-error (designator format-control &rest arguments)
  "Signal a `designator-error' about the location DESIGNATOR."
  (error 'designator-error :designator designator
                           :description (apply #'format nil format-control arguments)))

(defun check-location-properties (designator generators validators)
  "Signal a `designator-error' naming the property keys of DESIGNATOR that
no generator or validator understands."
  (let* ((understood (understood-location-properties generators validators))
         (unknown (remove-if (lambda (key) (member key understood :test #'property-key-p))
                             (property-keys designator))))
    (when unknown
      (location-designator-error
       designator "No location generator understands the propert~@p ~{~(~s~)~^, ~} (they understand ~{~(~s~)~^, ~})"
       (length unknown) unknown understood))))

(defun validate-location-solution (designator solution validators)
  "True when the VALIDATORS, in order, take SOLUTION for DESIGNATOR."
  (let ((verdict :unknown))
    (dolist (validator validators)
      (case (funcall (location-resolution-function-function validator) designator solution)
        (:accept (setf verdict :accept))
        (:maybe-reject (unless (eq verdict :accept) (setf verdict :maybe-reject)))
        (:unknown)
        (t (return-from validate-location-solution nil))))
    (not (eq verdict :maybe-reject))))

(defun validated-solutions (designator candidates validators)
  "The lazy list of the CANDIDATES the VALIDATORS take for DESIGNATOR, ending
after `*location-generator-max-retries*' rejections in a row."
  (labels ((from (cell)
             (loop with rejected = 0
                   while cell
                   do (if (validate-location-solution designator (car cell) validators)
                          (return (cut:lazy-cons (car cell) (from (cut:lazy-cdr cell))))
                          (progn
                            (incf rejected)
                            (when (> rejected *location-generator-max-retries*)
                              (return nil))
                            (setf cell (cut:lazy-cdr cell)))))))
    (from candidates)))

(defun resolve-location-designator (designator)
  "The lazy list of solutions of the location DESIGNATOR: the candidates of
the registered generators, by priority, that the registered validators take.
A `designator-error' when DESIGNATOR has properties none of them understands."
  (let ((generators (active-resolution-functions *location-generators*
                                                 *disabled-location-generators*))
        (validators (active-resolution-functions *location-validators*
                                                 *disabled-location-validators*)))
    (check-location-properties designator generators validators)
    (validated-solutions designator
                         (cut:lazy-mapcan (lambda (generator)
                                            (funcall (location-resolution-function-function generator)
                                                     designator))
                                          generators)
                         validators)))

(defmethod reference ((designator location-designator))
  (if (effective designator)
      (designator-data designator)
      (let ((solutions (resolve-location-designator designator)))
        (unless solutions
          (location-designator-error designator "The location designator ~a has no solution" designator))
        (setf (slot-value designator 'solutions) solutions)
        (mark-effective designator (cut:lazy-car solutions)))))

(defmethod next-solution ((designator location-designator))
  (reference designator)
  (or (successor designator)
      (let ((rest (cut:lazy-cdr (location-solutions designator))))
        (when rest
          (let ((next (make-designator (class-of designator) (description designator)
                                       :quantifier (quantifier designator))))
            (setf (slot-value next 'solutions) rest)
            (mark-effective next (cut:lazy-car rest))
            (equate designator next))))))

(setf (documentation 'location-solutions 'function)
      "The lazy list of the solutions of the location designator DESIGNATOR
from its current one on, NIL before it is referenced.")
