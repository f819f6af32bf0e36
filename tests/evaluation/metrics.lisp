;;;; Tests of the metrics: a task tree built by hand with motion records as the robot layer writes them.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

;;; The fixture: a plan of action designators whose motions a robot of the
;;; test's own carries out.  Its state is a base pose, two tool poses,
;;; joint positions and a clock; each motion attaches to its goal node the
;;; record the robot layer would (src/robot/motion-records.lisp), poses as
;;; pose-stamped in "map", and advances the clock by its :duration.

(defclass metrics-fixture-action (desig:action-designator) ()
  (:documentation "An action designator performed by the metrics tests' own exe:generic-perform."))

(defclass metrics-fixture-motion (desig:motion-designator) ()
  (:documentation "A motion designator carried out by the metrics tests' fixture robot."))

(defstruct fixture-robot
  "The state of the metrics tests' robot."
  (base '(0 0 0)) (left '(0 1 1)) (right '(0.5 0 1)) (joints '()) (clock 0d0) (motions 0))

(defvar *fixture-robot* nil
  "The fixture robot the motions of the running plan move.")

(defun fixture-designator (class properties)
  "A designator of CLASS with PROPERTIES, a plist whose NIL values are left out."
  (desig:make-designator (find-class class)
                         (loop for (key value) on properties by #'cddr
                               when value collect (list key value))))

(defun fixture-action (&rest properties)
  "A fixture action with PROPERTIES."
  (fixture-designator 'metrics-fixture-action properties))

(defun fixture-motion (&rest properties)
  "A fixture motion with PROPERTIES."
  (fixture-designator 'metrics-fixture-motion properties))

(defun map-pose (position)
  "The pose-stamped in the map at POSITION, (x y z)."
  (destructuring-bind (x y z) (mapcar (lambda (value) (float value 1d0)) position)
    (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector x y z) (cl-tf:make-identity-rotation))))

(defun attach-record (type start-time succeeded &rest properties)
  "Attach the record of the fixture robot's motion of TYPE, started at
START-TIME, to the running node, as the robot layer does."
  (cpl:attach-motion
   (list* :type type :index (1- (fixture-robot-motions *fixture-robot*))
          :start-time start-time :end-time (fixture-robot-clock *fixture-robot*)
          :succeeded succeeded properties)))

(defun tool-properties (robot left right)
  "The record properties of a tool motion of ROBOT to LEFT and RIGHT (positions or NIL)."
  (append (when left (list :left-start-pose (map-pose (fixture-robot-left robot))
                           :left-goal-pose (map-pose left)))
          (when right (list :right-start-pose (map-pose (fixture-robot-right robot))
                            :right-goal-pose (map-pose right)))))

(defmethod exe:generic-perform ((designator metrics-fixture-motion))
  (let* ((robot *fixture-robot*)
         (start-time (fixture-robot-clock robot)))
    (flet ((property (key) (desig:desig-prop-value designator key)))
      (incf (fixture-robot-motions robot))
      (incf (fixture-robot-clock robot) (property :duration))
      (ecase (property :type)
        (:going
         (if (property :fails)
             (progn (attach-record :going start-time nil :failure 'common-fail:navigation-pose-in-collision
                                   :base-goal-pose (map-pose (property :pose)))
                    (cpl:fail "The fixture's base goal is in collision."))
             (progn (attach-record :going start-time t
                                   :base-start-pose (map-pose (fixture-robot-base robot))
                                   :base-goal-pose (map-pose (property :pose)))
                    (setf (fixture-robot-base robot) (property :pose)))))
        ((:moving-tcp :moving-arm-joints)
         (apply #'attach-record (property :type) start-time t
                (tool-properties robot (property :left) (property :right)))
         (when (property :left) (setf (fixture-robot-left robot) (property :left)))
         (when (property :right) (setf (fixture-robot-right robot) (property :right))))
        (:moving-environment-joint
         (let ((joint (property :joint)))
           (attach-record :moving-environment-joint start-time t :object :kitchen :joint joint
                          :joint-start (float (or (getf (fixture-robot-joints robot) joint) 0) 1d0)
                          :joint-goal (float (property :position) 1d0))
           (setf (getf (fixture-robot-joints robot) joint) (property :position))))))))

(defun perform-motions (&rest motions)
  "Perform each of MOTIONS, property lists of fixture motions."
  (dolist (motion motions)
    (exe:perform (apply #'fixture-motion motion))))

(defmethod exe:generic-perform ((designator metrics-fixture-action))
  (flet ((property (key) (desig:desig-prop-value designator key)))
    (ecase (property :type)
      (:transporting
       (let ((attempt 0))
         (cpl:with-failure-handling ((cpl:plan-failure (failure)
                                       (declare (ignore failure))
                                       (when (< attempt 2) (cpl:retry))))
           (incf attempt)
           (exe:perform (fixture-action :type :fetching
                                        :fails (and (property :fail-first-fetch) (= attempt 1))))))
       (exe:perform (fixture-action :type :delivering :base-goal (property :base-goal))))
      (:fetching
       (perform-motions '(:type :going :pose (3 4 0) :duration 2)
                        '(:type :moving-tcp :right (0.5 0 2) :duration 1))
       (if (property :fails)
           (perform-motions '(:type :going :pose (100 100 0) :fails t :duration 0.5))
           (perform-motions '(:type :moving-tcp :right (0.5 2 2) :left (0 4 5) :duration 1.5))))
      (:delivering
       (perform-motions '(:type :moving-environment-joint :joint "door" :position 1.2d0 :duration 1)
                        (list :type :going :pose (property :base-goal) :duration 2)
                        '(:type :moving-arm-joints :left (9 9 9) :right (9 9 9) :duration 1)
                        '(:type :moving-tcp :right (0.5 2 3) :duration 1)
                        '(:type :moving-environment-joint :joint "door" :position 0 :duration 1)
                        '(:type :moving-environment-joint :joint "drawer" :position 0.3d0 :duration 1)))
      (:searching
       (perform-motions '(:type :going :pose (1 0 0) :duration 1)
                        '(:type :going :pose (5 5 0) :fails t :duration 1))))))

(cpl:def-top-level-cram-function metrics-fixture-plan (fail-first-fetch base-goal)
  "Transport with the fixture robot: fetch (the first attempt failing when
FAIL-FIRST-FETCH), then deliver from the base pose BASE-GOAL, (x y z)."
  (exe:perform (fixture-action :type :transporting :fail-first-fetch fail-first-fetch
                               :base-goal base-goal)))

(defun run-fixture-plan (fail-first-fetch base-goal)
  "Run the fixture plan with a fresh fixture robot; returns its task tree."
  (let* ((*fixture-robot* (make-fixture-robot))
         (cpl:*projection-clock* (lambda () (fixture-robot-clock *fixture-robot*))))
    (metrics-fixture-plan fail-first-fetch base-goal)
    (cpl:get-top-level-task-tree 'metrics-fixture-plan)))

;;; By hand, the run with the first fetch failing and the delivery from (3 0 1):
;;; base (0 0) -> (3 4): 5, the failed goal (100 100) moves nothing, (3 4)
;;; again: 0, -> (3 0): 4 in the plane (its height does not count): 9 m.
;;; Right tool (0.5 0 1) -> (0.5 0 2): 1, again: 0, -> (0.5 2 2): 2, then
;;; parking (not counted) and (0.5 2 2) -> (0.5 2 3): 1; left tool (0 1 1)
;;; -> (0 4 5): 5: 9 m.  Actions: transporting, two fetchings, delivering.
;;; Clock: 2 + 1 + 0.5 + 2 + 1 + 1.5 + 1 + 2 + 1 + 1 + 1 + 1 = 15 s.
;;; Joints: door 0 -> 1.2 -> 0, drawer 0 -> 0.3: 2.7.

(test metrics-of-a-hand-built-tree-are-the-distances-worked-out-by-hand
  (cpl:with-fresh-task-trees ()
    (let* ((tree (run-fixture-plan t '(3 0 1)))
           (metrics (cram-xform.evaluation:task-tree-metrics tree)))
      (is (close-p 9d0 (getf metrics :navigation-distance) 1d-9))
      (is (close-p 4d0 (cram-xform.evaluation:arm-gripper-distance tree :right) 1d-9))
      (is (close-p 5d0 (cram-xform.evaluation:arm-gripper-distance tree :left) 1d-9))
      (is (close-p 9d0 (getf metrics :gripper-distance) 1d-9))
      (is (close-p 18d0 (getf metrics :total-distance) 1d-9))
      (is (= 4 (getf metrics :actions)))
      (is (eq t (getf metrics :error)))
      (is (close-p 15d0 (getf metrics :duration) 1d-9))
      (is (close-p 2.7d0 (getf metrics :container-work) 1d-9))
      (is (equal '(:fetching)
                 (mapcar (lambda (node)
                           (desig:desig-prop-value (exe:perform-node-designator node) :type))
                         (cram-xform.evaluation:failed-actions tree)))))))

(test metrics-count-only-the-latest-run-of-a-tree
  (cpl:with-fresh-task-trees ()
    (run-fixture-plan t '(3 0 1))
    ;; The same tree again: nothing fails, and the delivery starts at (6 8 0),
    ;; 5 m from (3 4).  The first run's second fetching is stale now.
    (let* ((tree (run-fixture-plan nil '(6 8 0)))
           (metrics (cram-xform.evaluation:task-tree-metrics tree)))
      (is (eq tree (cpl:get-top-level-task-tree 'metrics-fixture-plan)))
      (is (close-p 10d0 (getf metrics :navigation-distance) 1d-9))
      (is (close-p 9d0 (getf metrics :gripper-distance) 1d-9))
      (is (= 3 (getf metrics :actions)))
      (is (null (getf metrics :error)))
      (is (close-p 11.5d0 (getf metrics :duration) 1d-9))
      (is (close-p 2.7d0 (getf metrics :container-work) 1d-9)))))

;;; A searching action that fails, and nothing handles it: no fetching or
;;; delivering failed, but the run did not do its task.

(cpl:def-top-level-cram-function failing-search-fixture-plan ()
  "Search with the fixture robot, which cannot reach the place to look from."
  (exe:perform (fixture-action :type :searching)))

(test a-run-that-a-failure-ended-is-an-error-run
  (cpl:with-fresh-task-trees ()
    (let* ((*fixture-robot* (make-fixture-robot))
           (cpl:*projection-clock* (lambda () (fixture-robot-clock *fixture-robot*))))
      (signals cpl:plan-failure (failing-search-fixture-plan))
      (let ((tree (cpl:get-top-level-task-tree 'failing-search-fixture-plan)))
        (is (null (cram-xform.evaluation:failed-actions tree)))
        (is (cram-xform.evaluation:error-task-tree-p tree))
        (is (= 1 (cram-xform.evaluation:action-count tree)))
        (is (close-p 1d0 (cram-xform.evaluation:navigation-distance tree) 1d-9))
        (is (zerop (cram-xform.evaluation:gripper-distance tree)))
        (is (close-p 2d0 (cram-xform.evaluation:projected-duration tree) 1d-9))))))
