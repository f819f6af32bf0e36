;;;; Motion records: what each performed motion did, attached to its task tree node, and reading them back for metrics.

(in-package #:cram-xform.robot)

;;; Every motion designator performed through exe:perform is a goal node of
;;; the task tree, (goal (perform ?designator)), whose parameter is the
;;; motion designator.  The process module that carries it out attaches one
;;; motion record to that node (cpl:attach-motion; read with
;;; cpl:task-tree-node-motions).  A record is a property list, so that the
;;; execution trace saves and loads it as it is (its poses through the
;;; designators layer's pose encoding):
;;;
;;;   (:type <motion type: :going, :moving-tcp, ...>
;;;    :index <the run's n-th motion, from 0>
;;;    :start-time <projection seconds> :end-time <projection seconds>
;;;    :succeeded <T, or NIL when the motion failed: it moved nothing (but
;;;                a gripper that closed on nothing is closed)>
;;;    :failure <the failure's class name, when it failed>
;;;    . <the motion's own properties>)
;;;
;;; The motion's own properties, poses being cl-tf pose-stamped in "map":
;;;   :going              :base-start-pose, :base-goal-pose
;;;   :moving-torso       :torso-start, :torso-goal (m)
;;;   :looking            :target-pose, :pan, :tilt (rad)
;;;   :detecting          :object-type, :detected (names of the objects seen)
;;;   :opening-gripper, :closing-gripper, :gripping
;;;                       :arms, :held (alist (arm . object name) after it)
;;;   :moving-tcp, :moving-arm-joints
;;;                       :left-start-pose, :left-goal-pose, :right-start-pose,
;;;                       :right-goal-pose (tool frames, for the arms it moves),
;;;                       :torso-start, :torso-goal
;;;   :moving-environment-joint
;;;                       :object, :joint, :joint-start, :joint-goal
;;; A failed motion has the goal poses it was asked for and no start poses.
;;; Times increase with :index; the records of a tree in time order are
;;; `task-tree-motion-records'.  The thesis' metrics read them so:
;;; navigation distance adds up the planar distances between the poses
;;; `navigation-poses' lists (the :base-start-pose of the first carried-out
;;; going motion, then every carried-out one's :base-goal-pose), gripper
;;; distance the 3D distances between the poses `tool-poses' lists for each
;;; arm (the same for moving-tcp's :left-/:right- poses); the parking and
;;; joint motions, whose tool poses are recorded too, are not part of them.

(defstruct (motion-context (:constructor make-motion-context (designator type index start-time)))
  "The motion being performed: its DESIGNATOR, TYPE, INDEX and START-TIME."
  designator type index start-time)

(defvar *current-motion* nil
  "The `motion-context' of the motion being performed in this thread.")

(defun current-motion ()
  "The motion being performed; an error outside one."
  (or *current-motion*
      (error "No motion is being performed: process module commands run inside exe:perform of a motion designator.")))

(defun call-with-motion (designator type function)
  "Call FUNCTION as the motion of DESIGNATOR, of TYPE, stamped with the
current projection clock."
  (let ((*current-motion* (make-motion-context designator type (next-motion-index)
                                               (projection-time-now))))
    (funcall function)))

(defun map-pose (pose)
  "POSE (a cl-tf pose in the map) as a pose-stamped in \"map\" stamped now."
  (cl-tf:make-pose-stamped "map" (projection-time-now) (cl-tf:origin pose) (cl-tf:orientation pose)))

(defun attach-motion-record (succeeded properties &optional failure)
  "Attach the record of the current motion, SUCCEEDED or not (with FAILURE's
class name), with PROPERTIES, to the running task tree node."
  (let ((motion (current-motion)))
    (cpl:attach-motion
     (list* :type (motion-context-type motion)
            :index (motion-context-index motion)
            :start-time (motion-context-start-time motion)
            :end-time (projection-time-now)
            :succeeded succeeded
            (append (when failure (list :failure failure)) properties)))))

(defun motion-done (duration &rest properties)
  "End the current motion: it took DURATION seconds, which the projection clock
advances by, and its record gets PROPERTIES.  Returns the record."
  (advance-projection-clock duration)
  (attach-motion-record t properties))

(defun motion-failed (failure-class &key properties description object pose
                                         (duration *failed-motion-time*))
  "End the current motion as failed before it moved anything: the clock
advances by DURATION (by default `*failed-motion-time*'), the record gets
PROPERTIES, and the plan failure FAILURE-CLASS (a common-fail class) is
signalled with DESCRIPTION, OBJECT and POSE."
  (advance-projection-clock duration)
  (attach-motion-record nil properties failure-class)
  (cpl:fail failure-class :description description :object object :pose pose))

;;; Reading records

(defun motion-record-property (record key)
  "The value of KEY (:base-goal-pose, :left-goal-pose, ...) in the motion RECORD."
  (getf record key))

(defun motion-record-type (record)
  "The type of motion (:going, :moving-tcp, ...) the motion RECORD is of."
  (getf record :type))

(defun motion-record-start-time (record)
  "The projection time at which the motion of RECORD started."
  (getf record :start-time))

(defun motion-record-end-time (record)
  "The projection time at which the motion of RECORD ended."
  (getf record :end-time))

(defun motion-record-succeeded-p (record)
  "True when the motion of RECORD was carried out; a failed one moved nothing,
but for a gripper that closed on nothing."
  (getf record :succeeded))

(defun motion-record-p (object)
  "True when OBJECT is a motion record as the process modules attach them."
  (and (consp object) (eq (first object) :type) (getf object :index) t))

(defun task-tree-motion-records (node &key type (succeeded nil succeeded-p))
  "The motion records attached to NODE (a task tree or a node) and the nodes
below it that the tree's latest run reached, in time order; only those of
TYPE when given, and only those that SUCCEEDED (true or false) when given."
  (let ((records '()))
    (cpl:map-task-tree
     (lambda (each)
       (unless (cpl:stale-task-tree-node-p each)
         (dolist (record (cpl:task-tree-node-motions each))
           (when (and (motion-record-p record)
                      (or (null type) (eq type (motion-record-type record)))
                      (or (not succeeded-p)
                          (eq (not succeeded) (not (motion-record-succeeded-p record)))))
             (push record records)))))
     node)
    (sort records (lambda (a b)
                    (or (< (motion-record-start-time a) (motion-record-start-time b))
                        (and (= (motion-record-start-time a) (motion-record-start-time b))
                             (< (getf a :index) (getf b :index))))))))

(defun navigation-poses (node)
  "The base poses of the navigation below NODE in time order: where the base
stood before its first carried-out going motion, then the goal pose of each
carried-out going motion (the poses navigation distance adds up)."
  (let ((records (task-tree-motion-records node :type :going :succeeded t)))
    (when records
      (cons (motion-record-property (first records) :base-start-pose)
            (mapcar (lambda (record) (motion-record-property record :base-goal-pose)) records)))))

(defun tool-poses (node arm)
  "The tool frame poses of ARM in the map below NODE in time order: the tool's
pose before the first carried-out moving-tcp motion of ARM, then ARM's goal
pose of each carried-out moving-tcp motion that moved ARM (the poses gripper
distance adds up)."
  (check-arm arm)
  (let* ((start-key (if (eq arm :left) :left-start-pose :right-start-pose))
         (goal-key (if (eq arm :left) :left-goal-pose :right-goal-pose))
         (records (remove-if-not (lambda (record) (motion-record-property record goal-key))
                                 (task-tree-motion-records node :type :moving-tcp :succeeded t))))
    (when records
      (cons (motion-record-property (first records) start-key)
            (mapcar (lambda (record) (motion-record-property record goal-key)) records)))))
