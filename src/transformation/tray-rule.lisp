;;;; The tray-rule (thesis Figure 3.8): up to three transports from one place to nearby targets put their objects on a tray, which is then carried to the targets.

(in-package #:cram-xform.transformation)

;;; Applicability (thesis section 3.1.4, task-transporting-with-tray): two
;;; transports, not transformed yet, from locations of equal descriptions
;;; whose targets lie within the location distance threshold of each other,
;;; in a plan that does not carry a tray yet (there is one tray); each
;;; solution is the path of one delivery, an anchor.  For each anchor the
;;; transformation asks task-transporting-with-tray-other-deliveries for
;;; the deliveries of the other transports that fit with the anchor's, and
;;; takes the anchor with the most (the thesis took the first one, which for
;;; targets in a row may be one at the end, within reach of a single other):
;;; its transport and the earliest others', up to `*carrier-capacity*'.
;;;
;;; The transformation, in the task tree:
;;; - each of those deliveries gets a code replacement: it delivers its
;;;   object onto the tray, (a location (on-carrier ?tray) (for ?object)),
;;;   instead of to its target; the replacement is called with each run's
;;;   own delivering designator, so it delivers that run's object;
;;; - a searching action for the tray, (an object (type tray)), is inserted
;;;   into the first of the transports, right after its fetch: the tray must
;;;   have been seen before an object can be put on it;
;;; - a transporting action for the tray is inserted after the last of the
;;;   transports: it fetches the tray with what stands on it and delivers it
;;;   to the targets' area.
;;; The tray's transport is a node of its own in the tree (a structural
;;; edit) rather than a second action hidden in the last delivery's
;;; replacement (the thesis' way, which leaves the tray's actions below that
;;; delivery, thesis section 5.2): the tree shows the tray being fetched and
;;; delivered as a transport of its own, metrics and later queries see it as
;;; one, and it runs from the tree.  The tray is found at run time, by
;;; perception, where the transports took their objects from (or at
;;; `*carrier-search-location*'); no pose of it is in the rule.
;;;
;;; Where the tray goes: a tray held by its rim goes down at a table's edge,
;;; so its target is (a location (carrier-edge-near ?pose) (for ?tray)),
;;; resolved in each run's world (pp-plans:carrier-edge-near): the edge, nearest
;;; ?pose, of the surface under it, ?pose being where the tray would bring
;;; its places, taken in order, closest to the targets (least squares),
;;; turned like the first target.  The objects then stand on the tray a few
;;; centimetres to decimetres from their targets, which the scenarios' goal
;;; check accepts: its planar tolerance is the rule's distance threshold,
;;; and its height tolerance allows for the tray's plate.

(defparameter *carrier-type* :tray
  "The object type of the carrier the tray-rule uses.")

(defparameter *carrier-capacity* 3
  "How many objects the tray-rule puts on one carrier (the tray's places).")

(defparameter *carrier-search-location* nil
  "The description (a list of properties, as (on \"CounterTop\") (name
\"...\")) of the location where the tray-rule's plan looks for the carrier,
or NIL to look where the transports take their objects from.")

(prolog:def-prolog-primitive carrier-type (type)
  "TYPE is the object type of the tray-rule's carrier, `*carrier-type*'."
  (prolog:unify-terms type *carrier-type*))

(prolog:def-prolog-primitive task-object-type (task type)
  "TYPE is the type of the object of the designator TASK performed."
  (and (node-p task)
       (let* ((designator (cram-xform.reasoning:task-designator task))
              (object (and designator (desig:desig-prop-value designator :object)))
              (object-type (and (desig:designator-p object) (desig:desig-prop-value object :type))))
         (and object-type (prolog:unify-terms type object-type)))))

(prolog:def-fact-group tray-rule-predicates ()
  (prolog:<- (task-carrier-transport ?top-level-name ?path ?transport)
    (carrier-type ?carrier-type)
    (task-transporting-action ?top-level-name ?path ?transport ?_)
    (task-object-type ?transport ?carrier-type))

  (prolog:<- (task-transporting-with-tray (?delivering-path))
    (top-level-name ?top-level-name)
    (top-level-path ?path)
    (not (task-carrier-transport ?top-level-name ?path ?_))
    (location-distance-threshold ?threshold)
    (task-transporting-action ?top-level-name ?path ?last-task ?_)
    (without-transformation ?last-task)
    (task-location-description-equal ?last-task ?before-last-task)
    (task-transporting-action ?top-level-name ?path ?before-last-task ?_)
    (not (== ?last-task ?before-last-task))
    (without-transformation ?before-last-task)
    (task-targets-nearby ?last-task ?before-last-task ?threshold)
    (subtask ?last-task ?delivering-task)
    (task-type ?delivering-task :delivering)
    (task-full-path ?delivering-task ?delivering-path))

  (prolog:<- (task-transporting-with-tray-other-deliveries ?first-delivering-path (?other-path))
    (bound ?first-delivering-path)
    (top-level-name ?top-level-name)
    (top-level-path ?path)
    (location-distance-threshold ?threshold)
    (task-of-path ?first-delivering-path ?delivering-task)
    (subtask ?task-transport ?delivering-task)
    (task-type ?task-transport :transporting)
    (task-transporting-action ?top-level-name ?path ?other-task-transport ?_)
    (not (== ?task-transport ?other-task-transport))
    (without-transformation ?other-task-transport)
    (task-location-description-equal ?task-transport ?other-task-transport)
    (task-targets-nearby ?task-transport ?other-task-transport ?threshold)
    (subtask ?other-task-transport ?other-delivering-task)
    (task-type ?other-delivering-task :delivering)
    (task-full-path ?other-delivering-task ?other-path)))

(defun object-type-of (designator)
  "The type of the object of the action DESIGNATOR."
  (desig:desig-prop-value (desig:desig-prop-value designator :object) :type))

(defun carrier-target-pose (target-poses object-types &key (carrier-type *carrier-type*))
  "The pose-stamped in the map for a carrier of CARRIER-TYPE that brings
objects of OBJECT-TYPES, standing in its places 0, 1, ... in that order, to
TARGET-POSES (where the objects would have stood): turned like the first
target, on the surface the targets stand on, where the sum of the squared
planar distances of the places from their targets is least."
  (let* ((orientation (cl-tf:orientation (first target-poses)))
         (count (length target-poses))
         (surface-height (/ (loop for pose in target-poses
                                  for type in object-types
                                  sum (- (cl-tf:z (cl-tf:origin pose))
                                         (cram-xform.robot:object-type-bottom-height type)))
                            count))
         (origin (cl-tf:v* (reduce #'cl-tf:v+
                                   (loop for pose in target-poses
                                         for type in object-types
                                         for index from 0
                                         collect (cl-tf:v- (cl-tf:origin pose)
                                                           (cl-tf:rotate
                                                            orientation
                                                            (cl-tf:origin (cram-xform.robot:tray-slot-pose
                                                                           index type))))))
                           (/ 1d0 count))))
    (cl-tf:make-pose-stamped desig:*map-frame* 0d0
                             (cl-tf:make-3d-vector (cl-tf:x origin) (cl-tf:y origin)
                                                   (+ surface-height
                                                      (cram-xform.robot:object-type-bottom-height
                                                       carrier-type)))
                             orientation)))

(defun carrier-delivery (designator ?carrier)
  "The delivering DESIGNATOR with the target of its object on ?CARRIER."
  (let ((?object (desig:desig-prop-value designator :object)))
    (desig:copy-designator designator
                           :new-description `((:target ,(desig:a location (on-carrier ?carrier)
                                                                 (for ?object)))))))

(defun deliver-onto-carrier (?carrier)
  "The code replacement of a delivery that puts its object on ?CARRIER (an
object designator, the run's copy of it): a function of the run's delivering
designator."
  (lambda (designator)
    (exe:generic-perform (carrier-delivery designator (run-copy ?carrier)))))

(defun carrier-candidates (top-level-name anchor-path)
  "The transport of the delivery at ANCHOR-PATH and, as a second value, the
other transports that may share a carrier with it, in the order they run."
  (let* ((anchor (cpl:task-tree-node-parent (schema-node top-level-name anchor-path)))
         (others '()))
    (prolog:do-solutions (bindings '(task-transporting-with-tray-other-deliveries ?anchor ?other)
                                   `((?anchor . ,anchor-path)))
      (pushnew (cpl:task-tree-node-parent
                (schema-node top-level-name (first (cut:var-value '?other bindings))))
               others))
    (values anchor (in-execution-order (remove anchor others)))))

(defun carrier-transports (input-schema top-level-name)
  "The transports the tray-rule puts on one carrier, in the order they run.
Of the anchors the solutions of INPUT-SCHEMA give (the delivery paths of
task-transporting-with-tray), the one whose transport has the most others
that fit with it (the first such): its transport and the earliest of those
others, at most `*carrier-capacity*' in all."
  (let ((best-anchor nil)
        (best-others '()))
    (dolist (bindings (cut:force-ll input-schema))
      (multiple-value-bind (anchor others)
          (carrier-candidates top-level-name (first (first (query-arguments 'tray-rule bindings))))
        (when (or (null best-anchor) (> (length others) (length best-others)))
          (setf best-anchor anchor
                best-others others))))
    (in-execution-order
     (cons best-anchor (loop for other in best-others
                             repeat (1- *carrier-capacity*)
                             collect other)))))

(defun tray-rule (input-schema top-level-name)
  "The tray-rule: put the objects of the transports `carrier-transports'
chooses from the anchors of INPUT-SCHEMA on a tray, in the task tree of
TOP-LEVEL-NAME (see the file's comment).  Returns those transports."
  (let* ((transports (carrier-transports input-schema top-level-name))
         (first-transport (first transports))
         (last-transport (first (last transports)))
         (first-designator (task-action-designator first-transport))
         (?carrier (desig:make-designator :object `((:type ,*carrier-type*))))
         (?search-location (desig:make-designator
                            :location (or *carrier-search-location*
                                          (desig:properties
                                           (desig:desig-prop-value first-designator :location)))))
         (?near (carrier-target-pose
                 (mapcar #'cram-xform.reasoning:task-target-pose transports)
                 (mapcar (lambda (transport) (object-type-of (task-action-designator transport)))
                         transports)))
         (?carrier-target (desig:a location (carrier-edge-near ?near) (for ?carrier))))
    (dolist (transport transports)
      (cpl:replace-task-code `(deliver-onto-carrier ?designator ,*carrier-type*)
                             (deliver-onto-carrier ?carrier)
                             (child-of-type transport :delivering)))
    (let ((searching (desig:an action (type searching)
                               (object ?carrier) (location ?search-location)))
          (fetching (child-of-type first-transport :fetching)))
      (if fetching
          (insert-action-node searching first-transport :after fetching)
          (insert-action-node searching (cpl:task-tree-node-parent first-transport)
                              :before first-transport)))
    (insert-action-node (desig:an action (type transporting)
                                  (object ?carrier)
                                  (location ?search-location)
                                  (target ?carrier-target))
                        (cpl:task-tree-node-parent last-transport)
                        :after last-transport)
    transports))

(register-transformation-rule tray-rule '(task-transporting-with-tray ?delivering-path))
