;;;; One projected run of a scenario: from its saved initial world, with a seed, to its task tree and goal check.

(in-package #:cram-xform.scenarios)

;;; A run binds *random-state* to a state made from its seed alone (all
;;; chance in a run comes from it), restores the scenario's initial world,
;;; and runs the scenario's top-level plan against the projected robot in a
;;; task tree registry of its own (cpl:with-fresh-task-trees), so that the
;;; run's tree belongs to the run: it is returned and nothing else keeps it.
;;; A plan failure no plan handled ends the plan, as in CRAM, and is
;;; recorded as the run's failure; other errors are bugs and go up.

(defstruct (scenario-run (:constructor make-scenario-run
                             (scenario seed task-tree goal-check failure duration wall-seconds
                              pictures)))
  "What one run of a scenario did: the SCENARIO, the SEED, its TASK-TREE,
its GOAL-CHECK, the plan FAILURE that ended it (or NIL), its projected
DURATION (s), the WALL-SECONDS it took, and the PICTURES it wrote."
  scenario seed task-tree goal-check failure duration wall-seconds pictures)

(setf (documentation 'scenario-run-p 'function) "True for a `scenario-run'."
      (documentation 'scenario-run-scenario 'function) "The scenario that ran."
      (documentation 'scenario-run-seed 'function) "The seed the run's random state was made from."
      (documentation 'scenario-run-task-tree 'function) "The run's task tree."
      (documentation 'scenario-run-goal-check 'function) "The run's `goal-check'."
      (documentation 'scenario-run-failure 'function)
      "The plan failure that ended the run, NIL when the plan succeeded."
      (documentation 'scenario-run-duration 'function) "The projected seconds the run took."
      (documentation 'scenario-run-wall-seconds 'function) "The wall-clock seconds the run took."
      (documentation 'scenario-run-pictures 'function)
      "The PNG files the run wrote, as (:start pathname :end pathname), NIL when none.")

(defun scenario-run-succeeded-p (run)
  "True when RUN's plan ended without a failure and its goal check passed."
  (and (null (scenario-run-failure run))
       (goal-check-passed-p (scenario-run-goal-check run))))

(defun scenario-run-failed-actions (run &key (types '(:fetching :delivering)))
  "The failed action tasks of RUN's tree whose action type is one of TYPES
(by default fetching and delivering: a run with one is an error run), as a
list of (type . designator) in tree order."
  (let ((failed '()))
    (cpl:map-task-tree
     (lambda (node)
       (when (and (exe:perform-node-p node)
                  (eq (cpl:task-tree-node-status node) :failed))
         (let* ((designator (exe:perform-node-designator node))
                (type (and (typep designator 'desig:action-designator)
                           (desig:desig-prop-value designator :type))))
           (when (member type types)
             (push (cons type designator) failed)))))
     (scenario-run-task-tree run))
    (nreverse failed)))

(defun scenario-run-navigation-distance (run)
  "The planar distance (m) RUN's base travelled: between the start pose and
the goal poses of its carried-out going motions, in time order."
  (let ((poses (cram-xform.robot:navigation-poses (scenario-run-task-tree run))))
    (loop for (from to) on poses
          while to
          sum (sqrt (+ (expt (- (cl-tf:x (cl-tf:origin to)) (cl-tf:x (cl-tf:origin from))) 2)
                       (expt (- (cl-tf:y (cl-tf:origin to)) (cl-tf:y (cl-tf:origin from))) 2))))))

(defun picture-pathname (directory scenario seed moment)
  "The PNG file of SCENARIO's run with SEED at MOMENT (:start or :end) in DIRECTORY."
  (merge-pathnames (format nil "~(~a~)-seed-~d-~(~a~).png" (scenario-name scenario) seed moment)
                   (uiop:ensure-directory-pathname directory)))

(defun run-scenario (scenario &key (seed 1) (items 4) task-tree pictures-directory before-run
                                   (goal-tolerance *goal-position-tolerance*))
  "Run SCENARIO (a scenario, a scenario's name, or a thesis scenario's number
with ITEMS for scenario 1, see `find-scenario') once: restore its
initial world, bind *random-state* to a state made from SEED, run its
top-level plan with the projected robot and check its goals.  With
TASK-TREE (a task tree, for instance one a transformation rule changed), the
plan runs in that tree, following its code replacements; else in a new one.
With PICTURES-DIRECTORY, PNGs of the kitchen at the start and at the end are
written there.  BEFORE-RUN, when given, is called with the world once it is
restored, before anything else (to change the world for one run: remove an
object, block a place).  Returns a `scenario-run' with the tree and the goal
check."
  (let ((scenario (find-scenario scenario :items items))
        (start (cpl:wall-time)))
    (with-scenario-world (scenario)
      (let ((*random-state* (sb-ext:seed-random-state seed))
            (pictures '()))
        (when before-run
          (funcall before-run btr:*current-bullet-world*))
        (when pictures-directory
          (setf pictures (list :start (save-kitchen-picture
                                       (picture-pathname pictures-directory scenario seed :start)))))
        (cpl:with-fresh-task-trees ()
          (when task-tree
            (cpl:register-top-level-task-tree (scenario-plan scenario) task-tree))
          (let ((failure nil)
                (clock (cram-xform.robot:make-projection-clock)))
            (cram-xform.robot:with-projection-clock (clock)
              (cram-xform.robot:with-projected-robot
                (handler-case (apply (scenario-plan scenario) (scenario-arguments scenario))
                  (cpl:plan-failure (condition)
                    (setf failure condition)))))
            (let ((goal-check (check-goals scenario :tolerance goal-tolerance)))
              (when pictures-directory
                (setf pictures (append pictures
                                       (list :end (save-kitchen-picture
                                                   (picture-pathname pictures-directory scenario
                                                                     seed :end))))))
              (make-scenario-run scenario seed
                                 (cpl:get-top-level-task-tree (scenario-plan scenario))
                                 goal-check failure
                                 (cram-xform.robot:projection-clock-time clock)
                                 (- (cpl:wall-time) start)
                                 pictures))))))))

(defmethod print-object ((run scenario-run) stream)
  (print-unreadable-object (run stream :type t)
    (format stream "~(~a~) seed ~d ~:[failed~;succeeded~]~@[ (~a)~]"
            (scenario-name (scenario-run-scenario run)) (scenario-run-seed run)
            (scenario-run-succeeded-p run)
            (let ((failure (scenario-run-failure run)))
              (and failure (type-of failure))))))
