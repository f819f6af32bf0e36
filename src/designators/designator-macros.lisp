;;;; The a, an and all macros: writing designators as CRAM does, (an action (type fetching) (object ?obj)).

(in-package #:cram-xform.designators)

;;; Each property is (key value...).  Keys are never evaluated: a key becomes
;;; the keyword of its name.  Values:
;;;   ?variable            evaluated (a Lisp variable whose name starts with ?);
;;;   *special*            evaluated (a variable written with earmuffs);
;;;   nil, t, a keyword    themselves;
;;;   any other symbol     the keyword of its name: fetching -> :fetching;
;;;   a string, a number   themselves;
;;;   (a type ...), (an type ...), (all type ...)
;;;                        a nested designator, whatever package those
;;;                        symbols are in;
;;;   (:key ...)           a list, its elements read by the same rules:
;;;                        (:left :right), (:left ?arm);
;;;   any other list       a Lisp form, evaluated:
;;;                        (cl-tf:make-pose-stamped "map" 0 ...).
;;; A property (when test property...) adds its properties only when TEST,
;;; read as a value, is true, as CRAM's desig:when.

(defun symbol-named-p (object &rest names)
  "True when OBJECT is a symbol whose name is one of NAMES."
  (and (symbolp object) (member (symbol-name object) names :test #'string=)))

(defun evaluated-symbol-p (symbol)
  "True when the designator value SYMBOL is a variable to evaluate: a ?variable
or a *special*."
  (let ((name (symbol-name symbol)))
    (and (> (length name) 1)
         (or (char= (char name 0) #\?)
             (and (> (length name) 2) (char= (char name 0) #\*)
                  (char= (char name (1- (length name))) #\*))))))

(defun designator-form-p (form)
  "True when FORM writes a nested designator: (a ...), (an ...) or (all ...)."
  (and (consp form) (symbol-named-p (first form) "A" "AN" "ALL")))

(defun value-form (value)
  "The form that computes the designator property VALUE as written."
  (cond ((null value) nil)
        ((eq value t) t)
        ((keywordp value) value)
        ((symbolp value)
         (if (evaluated-symbol-p value)
             value
             (intern (symbol-name value) :keyword)))
        ((atom value) value)
        ((designator-form-p value)
         `(,(ecase (intern (symbol-name (first value)) :keyword)
              (:a 'a) (:an 'an) (:all 'all))
           ,@(rest value)))
        ((keywordp (first value))
         `(list ,@(mapcar #'value-form value)))
        (t value)))

(defun property-form (property)
  "The form that computes the list of properties PROPERTY, as written, adds."
  (unless (and (consp property) (alexandria:proper-list-p property) (symbolp (first property))
               (first property))
    (error "The designator property ~s is not a list (key value...) with a symbol key." property))
  (if (and (symbol-named-p (first property) "WHEN") (cddr property))
      `(when ,(value-form (second property))
         (append ,@(mapcar #'property-form (cddr property))))
      `(list (list ,(intern (symbol-name (first property)) :keyword)
                   ,@(mapcar #'value-form (rest property))))))

(defun description-form (properties)
  "The form that computes the description of the designator properties PROPERTIES."
  `(append ,@(mapcar #'property-form properties)))

(defun designator-type-keyword (type)
  "The keyword of the designator type TYPE as written (a symbol or a string)."
  (unless (or (symbolp type) (stringp type))
    (error "The designator type ~s is not a symbol." type))
  (intern (string-upcase (string type)) :keyword))

(defmacro a (type &rest properties)
  "A designator of TYPE (location, object, action, motion) with PROPERTIES,
each (key value...), written as in CRAM: (a location (pose ?pose)).  Keys
become keywords; ?variables and *specials* are evaluated, other symbols become
keywords, strings and numbers stay, (a ...)/(an ...) nest designators,
(:key ...) lists are data and other lists are Lisp forms, evaluated."
  `(make-designator ,(designator-type-keyword type) ,(description-form properties)
                    :quantifier :a))

(defmacro an (type &rest properties)
  "A designator of TYPE with PROPERTIES, as `a' makes it: (an action (type
fetching) (object ?object))."
  `(make-designator ,(designator-type-keyword type) ,(description-form properties)
                    :quantifier :an))

(defmacro all (type &rest properties)
  "A designator of TYPE (also in the plural: objects) with PROPERTIES, as `a'
makes it, describing all the entities that fit: (all objects (type cup))."
  `(make-designator ,(designator-type-keyword type) ,(description-form properties)
                    :quantifier :all))
