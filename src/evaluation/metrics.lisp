;;;; The metrics of one run, read off its task tree (thesis chapter 4, DESIGN.md "Metrics").
;;;;
;;;; Everything here reads the tree as the tree's latest run left it: nodes
;;;; that run did not reach (stale nodes of earlier runs of the same tree, as
;;;; a transformed plan that runs again and again has) count for nothing.
;;;; The poses come from the motion records the robot layer attaches to the
;;;; motions' goal nodes (see src/robot/motion-records.lisp):
;;;;
;;;;   navigation distance  the planar distances between the base poses
;;;;                        `cram-xform.robot:navigation-poses' lists, added up;
;;;;   gripper distance     per arm, the 3D distances between the tool poses
;;;;                        `cram-xform.robot:tool-poses' lists, added over both arms;
;;;;   total distance       the two added;
;;;;   actions              the perform nodes of action designators that ran,
;;;;                        each attempt of a retried action being a node of its own;
;;;;   error                a fetching or delivering action failed, or a failure
;;;;                        no plan handled ended the run;
;;;;   duration             the projection seconds from the start to the end of the run;
;;;;   container work       the travel of the environment joints the robot moved
;;;;                        (radians of a door plus metres of a drawer), opening
;;;;                        and closing alike.

(in-package #:cram-xform.evaluation)

(defparameter *error-action-types* '(:fetching :delivering)
  "The action types whose failure makes a run an error run, as in the thesis.")

(defun planar-distance (pose other-pose)
  "The distance in the x-y plane between the origins of POSE and OTHER-POSE."
  (let ((origin (cl-tf:origin pose))
        (other-origin (cl-tf:origin other-pose)))
    (sqrt (+ (expt (- (cl-tf:x other-origin) (cl-tf:x origin)) 2)
             (expt (- (cl-tf:y other-origin) (cl-tf:y origin)) 2)))))

(defun spatial-distance (pose other-pose)
  "The distance in space between the origins of POSE and OTHER-POSE."
  (cl-tf:v-dist (cl-tf:origin pose) (cl-tf:origin other-pose)))

(defun path-length (poses distance)
  "The sum of DISTANCE (a function of two poses) between each of POSES, a
list in the order they were visited, and the next; 0 for fewer than two."
  (loop for (from to) on poses
        while to
        sum (funcall distance from to) into length
        finally (return (float length 1d0))))

(defun navigation-distance (task-tree)
  "The metres the base of the robot travelled in the latest run of TASK-TREE:
the planar distances between its start pose and the goal poses of its
carried-out navigation motions, in time order, added up."
  (path-length (cram-xform.robot:navigation-poses task-tree) #'planar-distance))

(defun arm-gripper-distance (task-tree arm)
  "The metres the tool frame of ARM (:left or :right) travelled in the latest
run of TASK-TREE: the distances between its start pose and the goal poses of
its carried-out moving-tcp motions, in time order, added up."
  (path-length (cram-xform.robot:tool-poses task-tree arm) #'spatial-distance))

(defun gripper-distance (task-tree)
  "The metres the tool frames of both arms travelled in the latest run of
TASK-TREE (see `arm-gripper-distance'), added."
  (loop for arm in cram-xform.robot:*arms*
        sum (arm-gripper-distance task-tree arm) into distance
        finally (return (float distance 1d0))))

(defun reached-node-p (node)
  "True when NODE ran in the latest run of its tree: it was reached, and started."
  (and (not (cpl:stale-task-tree-node-p node))
       (not (eq (cpl:task-tree-node-status node) :created))))

(defun action-node-designator (node)
  "The action designator the perform goal node NODE performed, or NIL when
NODE performed none (it is another node, or performed a motion)."
  (and (exe:perform-node-p node)
       (let ((designator (exe:perform-node-designator node)))
         (and (typep designator 'desig:action-designator) designator))))

(defun action-type (designator)
  "The type of the action designator DESIGNATOR, a keyword, or NIL."
  (let ((type (desig:desig-prop-value designator :type)))
    (and (symbolp type) type)))

(defun performed-actions (task-tree &key types)
  "The perform goal nodes of action designators that ran in the latest run of
TASK-TREE, in tree order; only those whose action type is one of TYPES when
TYPES is given."
  (let ((nodes '()))
    (cpl:map-task-tree
     (lambda (node)
       (let ((designator (and (reached-node-p node) (action-node-designator node))))
         (when (and designator (or (null types) (member (action-type designator) types)))
           (push node nodes))))
     task-tree)
    (nreverse nodes)))

(defun action-count (task-tree)
  "How many action designators the latest run of TASK-TREE performed, every
attempt of a retried action counted."
  (length (performed-actions task-tree)))

(defun failed-actions (task-tree &key (types *error-action-types*))
  "The perform goal nodes of actions of TYPES (by default fetching and
delivering) that failed in the latest run of TASK-TREE, in tree order."
  (remove-if-not (lambda (node) (eq (cpl:task-tree-node-status node) :failed))
                 (performed-actions task-tree :types types)))

(defun error-task-tree-p (task-tree)
  "True when the latest run of TASK-TREE is an error run: one of its fetching
or delivering actions failed, or a failure no plan handled ended it (the
thesis leaves such runs out of the distance statistics: they did not do the
whole task)."
  (or (eq (cpl:task-tree-node-status task-tree) :failed)
      (and (failed-actions task-tree) t)))

(defun projected-duration (task-tree)
  "The projection seconds the latest run of TASK-TREE took, from its start to
its end (to now, while it runs)."
  (let ((started (cpl:task-tree-node-started-time task-tree)))
    (if started
        (- (or (cpl:task-tree-node-ended-time task-tree) (cpl:projection-time)) started)
        0d0)))

(defun container-work (task-tree)
  "The travel of the environment joints (container doors and drawers) the
robot moved in the latest run of TASK-TREE: the absolute differences between
start and goal of its carried-out environment joint motions, added up, in
radians for doors and metres for drawers."
  (loop for record in (cram-xform.robot:task-tree-motion-records
                       task-tree :type :moving-environment-joint :succeeded t)
        sum (abs (- (cram-xform.robot:motion-record-property record :joint-goal)
                    (cram-xform.robot:motion-record-property record :joint-start)))
          into work
        finally (return (float work 1d0))))

(defun task-tree-metrics (task-tree)
  "The metrics of the latest run of TASK-TREE, as the property list a sample
function returns: :navigation-distance, :gripper-distance, :total-distance
(metres), :actions, :error (a boolean), :duration (projection seconds) and
:container-work (see the file's header)."
  (let ((navigation (navigation-distance task-tree))
        (gripper (gripper-distance task-tree)))
    (list :navigation-distance navigation
          :gripper-distance gripper
          :total-distance (+ navigation gripper)
          :actions (action-count task-tree)
          :error (error-task-tree-p task-tree)
          :duration (projected-duration task-tree)
          :container-work (container-work task-tree))))
