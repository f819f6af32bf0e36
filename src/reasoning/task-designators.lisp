;;;; What a task tree node did, read off its designator: action type, location and object descriptions, poses.

(in-package #:cram-xform.reasoning)

;;; Every exe:perform is a goal node whose parameter is the designator it
;;; performed; that designator says what the task was: its type (transporting,
;;; fetching, navigating, ...), where it took its object from (its location's
;;; description), which object (its object's description) and where to
;;; (its target).  Descriptions are the designators' properties, compared
;;; with EQUAL, as the thesis compares location descriptions.

(defvar *location-distance-threshold* 0.5d0
  "The distance in metres within which two locations count as nearby, the
value of the predicate location-distance-threshold (the thesis' 50 cm).")

(defun task-designator (node)
  "The designator the task tree node NODE performed, NIL when NODE is no
perform goal node."
  ;; A node recorded by exe:perform has exe:*perform-form* itself as its
  ;; form; one loaded from a trace has a copy.
  (and (or (eq (cpl:task-tree-node-form node) exe:*perform-form*) (exe:perform-node-p node))
       (let ((designator (exe:perform-node-designator node)))
         (and (desig:designator-p designator) designator))))

(defun designator-action-type (designator)
  "The type of DESIGNATOR, a keyword such as :transporting, or NIL."
  ;; The designator macros make property keys keywords: look for :type by
  ;; identity first, which is most of the cost of the reasoning predicates.
  (let* ((property (assoc :type (desig:properties designator)))
         (type (if property (second property) (desig:desig-prop-value designator :type))))
    (and type (symbolp type) type)))

(defun task-action-type (node)
  "The type of the action (or motion) the task tree node NODE performed, NIL
when it performed none."
  (let ((designator (task-designator node)))
    (and designator (designator-action-type designator))))

(defun property-description (designator key)
  "The description of DESIGNATOR's property KEY: the properties of the
designator that is its value, or the value itself; NIL when it has none."
  (let ((value (desig:desig-prop-value designator key)))
    (if (desig:designator-p value)
        (desig:properties value)
        value)))

(defun task-location-description (node)
  "The description of the location the action of NODE took its object from
(its designator's location property), or NIL."
  (let ((designator (task-designator node)))
    (and designator (property-description designator :location))))

(defun task-object-description (node)
  "The description of the object the action of NODE acted on (its
designator's object property), or NIL."
  (let ((designator (task-designator node)))
    (and designator (property-description designator :object))))

(defun value-pose (value)
  "The pose VALUE stands for: VALUE itself when it is a pose; for a location
designator the pose it was given or resolved to; for an object designator
the pose it was last seen at; NIL when there is none.  Nothing is resolved
here: reasoning over a trace must not sample new locations."
  (cond ((cl-tf:pose-p value) value)
        ((desig:designator-p value)
         (let ((current (desig:current-desig value)))
           (or (value-pose (desig:desig-prop-value current :pose))
               (let ((data (and (desig:effective current) (desig:designator-data current))))
                 (cond ((cl-tf:pose-p data) data)
                       ((typep data 'desig:object-designator-data) (desig:object-pose data)))))))
        (t nil)))

(defun task-property-pose (node key)
  "The pose of the value of the property KEY of NODE's designator, or NIL."
  (let ((designator (task-designator node)))
    (and designator (value-pose (desig:desig-prop-value designator key)))))

(defun task-target-pose (node)
  "The pose of the target of the action of NODE, or NIL."
  (task-property-pose node :target))
