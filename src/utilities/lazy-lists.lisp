;;;; Lazy lists as in CRAM: conses whose car is computed and whose cdr may be a tail not yet forced.

(in-package #:cram-xform.utilities)

;;; A lazy list is NIL or a cons whose car is an element already computed and
;;; whose cdr is a lazy list or a LAZY-TAIL, the promise of one.  Forcing a
;;; tail (LAZY-CDR) replaces it by what it computed, so a fully forced lazy list
;;; is an ordinary list and CAR, FIRST or DOLIST work on what has been forced.
;;; Nothing here forces more than it is asked for: mapping, filtering or taking
;;; from a lazy list computes the source's elements only as the result's
;;; elements are asked for, and a consumer that walks a lazy list without
;;; keeping its head lets the elements behind it be collected.

(defstruct (lazy-tail (:constructor make-lazy-tail (generator))
                      (:copier nil))
  "The not yet computed rest of a lazy list: GENERATOR, a function of no
arguments, returns that rest (NIL or a lazy list)."
  (generator (error "A lazy tail needs a generator.") :type function :read-only t))

(setf (documentation 'make-lazy-tail 'function)
      "A lazy tail whose rest of the list is computed by GENERATOR, a function
of no arguments, when it is first asked for."
      (documentation 'lazy-tail-p 'function)
      "True when OBJECT is a lazy tail, the unforced rest of a lazy list.")

(defmacro lazy-cons (element tail-form)
  "A lazy list whose first element is ELEMENT, evaluated now, and whose rest
is the value of TAIL-FORM, evaluated only when the rest is first asked for."
  `(cons ,element (make-lazy-tail (lambda () ,tail-form))))

(declaim (inline lazy-car))
(defun lazy-car (lazy-list)
  "The first element of LAZY-LIST, NIL when it is empty.  It is already
computed, so this is CAR."
  (car lazy-list))

(defun force-lazy-tail (lazy-list)
  "Compute the rest of LAZY-LIST, a cons whose cdr is a lazy tail, store it in
place of the tail and return it."
  (setf (cdr lazy-list) (funcall (lazy-tail-generator (cdr lazy-list)))))

(declaim (inline lazy-cdr))
(defun lazy-cdr (lazy-list)
  "The rest of LAZY-LIST, computing it if it has not been computed yet."
  (if (and (consp lazy-list) (lazy-tail-p (cdr lazy-list)))
      (force-lazy-tail lazy-list)
      (cdr lazy-list)))

(defun force-ll (lazy-list)
  "Compute every element of LAZY-LIST and return it, now an ordinary list.
Never returns for an infinite lazy list."
  (loop for cell = lazy-list then (lazy-cdr cell)
        while cell)
  lazy-list)

(defun lazy-elt (lazy-list index)
  "The element at INDEX (from 0) of LAZY-LIST, computing only the elements up
to it; NIL when LAZY-LIST is shorter."
  (loop repeat index
        for cell = (lazy-cdr lazy-list) then (lazy-cdr cell)
        do (setf lazy-list cell)
        while cell)
  (car lazy-list))

(defun lazy-skip (count lazy-list)
  "LAZY-LIST without its first COUNT elements."
  (loop repeat count
        while lazy-list
        do (setf lazy-list (lazy-cdr lazy-list)))
  lazy-list)

(defun check-lazy-list-parameters (operator parameters variables)
  "Signal an error unless PARAMETERS, given to OPERATOR (cont or next) in a
lazy-list over VARIABLES, has one form per variable."
  (unless (= (length parameters) (length variables))
    (error "~s in a lazy-list over ~s needs ~d parameter~:p, got ~s."
           operator variables (length variables) parameters)))

(defun make-lazy-list-generator-form (generator variables body)
  "The definition of the local generator function GENERATOR of a LAZY-LIST
form with the parameters VARIABLES and the BODY."
  (let ((top (gensym "NEXT-ELEMENT")))
    `(,generator ,variables
       (declare (ignorable ,@variables))
       (tagbody
          ,top
          (macrolet ((cont (value &rest parameters)
                       (check-lazy-list-parameters 'cont parameters ',variables)
                       (let ((element (gensym "ELEMENT"))
                             (temporaries (loop repeat (length parameters)
                                                collect (gensym "PARAMETER"))))
                         `(let* ((,element ,value)
                                 ,@(mapcar #'list temporaries parameters))
                            (return-from ,',generator
                              (lazy-cons ,element (,',generator ,@temporaries))))))
                     (next (&rest parameters)
                       (check-lazy-list-parameters 'next parameters ',variables)
                       `(progn (psetq ,@(mapcan #'list ',variables parameters))
                               (go ,',top)))
                     (finish (&optional (value nil value-p))
                       (if value-p
                           `(return-from ,',generator (list ,value))
                           `(return-from ,',generator nil))))
            ,@body))
       nil)))

(macrolet ((define-generator-form (name lambda-list documentation)
             `(defmacro ,name ,lambda-list
                ,documentation
                (declare (ignore ,@(remove '&rest (remove '&optional lambda-list))))
                `(error "~s is used outside the body of a lazy-list." ',',name))))
  (define-generator-form cont (value &rest parameters)
    "Inside LAZY-LIST: VALUE is the next element; the body runs again with
PARAMETERS when the element after it is asked for.")
  (define-generator-form next (&rest parameters)
    "Inside LAZY-LIST: produce no element and run the body again at once with
PARAMETERS.")
  (define-generator-form finish (&optional value)
    "Inside LAZY-LIST: end the list, VALUE (when given) being its last element."))

(defmacro lazy-list ((&rest parameters) &body body)
  "A lazy list computed by BODY, CRAM's generator form.  PARAMETERS are like
LET's bindings (a symbol alone starts as NIL) and BODY runs with them bound
each time an element is needed, the first time now.  Inside BODY:
  (cont value . parameters)  VALUE is the next element; BODY runs again with
                             the PARAMETERS given when the element after it
                             is asked for;
  (next . parameters)        produce no element, run BODY again at once with
                             the PARAMETERS given;
  (finish [value])           end the list, VALUE (when given) being its last
                             element.
BODY ending normally ends the list.  Example, the numbers 0 to 9:
  (lazy-list ((i 0)) (when (< i 10) (cont i (1+ i))))"
  (let ((generator (gensym "GENERATOR"))
        (bindings (mapcar (lambda (parameter)
                            (if (consp parameter) parameter (list parameter nil)))
                          parameters)))
    `(labels (,(make-lazy-list-generator-form generator (mapcar #'first bindings) body))
       (,generator ,@(mapcar #'second bindings)))))

(defun lazy-mapcar (function lazy-list &rest more-lazy-lists)
  "A lazy list of FUNCTION applied to the elements of LAZY-LIST (and of
MORE-LAZY-LISTS, element by element, up to the shortest), computed as asked."
  (if more-lazy-lists
      (labels ((map-from (cells)
                 (unless (member nil cells)
                   (lazy-cons (apply function (mapcar #'car cells))
                              (map-from (mapcar #'lazy-cdr cells))))))
        (map-from (cons lazy-list more-lazy-lists)))
      (labels ((map-from (cell)
                 (when cell
                   (lazy-cons (funcall function (car cell))
                              (map-from (lazy-cdr cell))))))
        (map-from lazy-list))))

(defun lazy-mapcan (function lazy-list &rest more-lazy-lists)
  "A lazy list of the elements of the (lazy) lists that FUNCTION returns for
the elements of LAZY-LIST (and MORE-LAZY-LISTS, element by element),
concatenated as they are asked for."
  (labels ((source-rest (cells)
             (if more-lazy-lists (mapcar #'lazy-cdr cells) (lazy-cdr cells)))
           (source-empty-p (cells)
             (if more-lazy-lists (member nil cells) (null cells)))
           (result-of (cells)
             (let ((result (if more-lazy-lists
                               (apply function (mapcar #'car cells))
                               (funcall function (car cells)))))
               (unless (listp result)
                 (error "lazy-mapcan: ~s returned ~s, which is not a list."
                        function result))
               result))
           (from-source (cells)
             (loop until (source-empty-p cells)
                   do (let ((result (result-of cells)))
                        (when result
                          (return (from-result result cells)))
                        (setf cells (source-rest cells)))))
           (from-result (result cells)
             (lazy-cons (car result)
                        (let ((more (lazy-cdr result)))
                          (if more
                              (from-result more cells)
                              (from-source (source-rest cells)))))))
    (from-source (if more-lazy-lists (cons lazy-list more-lazy-lists) lazy-list))))

(defun lazy-filter (predicate lazy-list)
  "A lazy list of the elements of LAZY-LIST for which PREDICATE is true.
When PREDICATE returns a true second value, the element it accepts is the
last one (as in CRAM)."
  (labels ((from (cell)
             (loop while cell
                   do (multiple-value-bind (keep last) (funcall predicate (car cell))
                        (cond ((and keep last) (return (list (car cell))))
                              (keep (return (lazy-cons (car cell) (from (lazy-cdr cell)))))
                              (t (setf cell (lazy-cdr cell))))))))
    (from lazy-list)))

(defun lazy-append (&rest lazy-lists)
  "A lazy list of the elements of LAZY-LISTS one after the other, each forced
only as its elements are asked for."
  (labels ((from (cell remaining)
             (loop
               (when cell
                 (return (lazy-cons (car cell) (from (lazy-cdr cell) remaining))))
               (when (null remaining)
                 (return nil))
               (setf cell (pop remaining)))))
    (from nil lazy-lists)))

(defun lazy-take (count lazy-list)
  "A lazy list of the first COUNT elements of LAZY-LIST; it never forces
LAZY-LIST beyond them."
  (labels ((from (cell remaining)
             (when (and cell (plusp remaining))
               (if (= remaining 1)
                   (list (car cell))
                   (lazy-cons (car cell) (from (lazy-cdr cell) (1- remaining)))))))
    (from lazy-list count)))

(defun lazy-fold (function lazy-list &key (initial-value nil initial-value-p))
  "Reduce LAZY-LIST with FUNCTION from the left, like REDUCE."
  (let ((accumulator (if initial-value-p initial-value (car lazy-list)))
        (cell (if initial-value-p lazy-list (lazy-cdr lazy-list))))
    (loop while cell
          do (setf accumulator (funcall function accumulator (car cell))
                   cell (lazy-cdr cell)))
    accumulator))

(defmacro lazy-dolist ((variable lazy-list &optional result) &body body)
  "Like DOLIST over LAZY-LIST, forcing one element at a time and keeping no
reference to the elements already visited."
  (let ((cell (gensym "CELL")))
    `(do ((,cell ,lazy-list (lazy-cdr ,cell)))
         ((null ,cell) ,result)
       (let ((,variable (car ,cell)))
         ,@body))))
