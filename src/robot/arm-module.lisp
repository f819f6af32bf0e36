;;;; The arms process module: moving tool frames to goal poses through IK with collision checks, and setting arm joints.

(in-package #:cram-xform.robot)

;;; moving-tcp solves IK for each goal (the torso may move: the first arm's
;;; solve searches the torso's range, the second keeps the height found, or
;;; the other way round), checks the resulting configuration for collisions
;;; and sets the joints; the objects the grippers hold move with them.  A
;;; goal may come with the configuration a check found for it (the joint
;;; states of `reachable-p' or `grasp-configurations'): the solve then starts
;;; there, at its torso height, so that the motion finds what the check found
;;; instead of searching again from another random start.  The
;;; collision mode says what the robot and the objects it carries may touch:
;;; :avoid-all nothing, :allow-hand the moving grippers may touch the
;;; collision object (any item when none is given), and that object, when
;;; held, anything (it is being lifted or put down), :allow-all anything.  moving-arm-joints sets joints
;;; directly (:park is the parked pose) and fails when the robot would collide.

(def-process-module arms (move-tcp move-arm-joints)
  "Carries out moving-tcp and moving-arm-joints motions.")

(defparameter *collision-modes* '(:avoid-all :allow-hand :allow-all)
  "The collision modes moving-tcp knows.")

(defun collision-object-name (object)
  "The world name of the collision OBJECT (a designator, a world object or a name), or NIL."
  (cond ((null object) nil)
        ((typep object 'desig:object-designator) (desig:object-designator-name object))
        ((typep object 'btr:object) (btr:name object))
        (t object)))

(defun arm-allowed-collisions (robot arm mode object)
  "The allowed collisions of a moving-tcp motion of ROBOT's ARM in collision
MODE with the collision OBJECT (a name or NIL: every item of ROBOT's world)."
  (ecase mode
    (:avoid-all '())
    (:allow-hand (loop for name in (if object
                                       (list object)
                                       (loop for each in (btr:objects (btr:world robot))
                                             when (typep each 'btr:item) collect (btr:name each)))
                       append (gripper-allowed-collisions arm name)))
    (:allow-all '((t t)))))

(defun reach-arm-goal (robot arm goal torso allowed-collisions configuration)
  "Joint states (with the torso joint) of ROBOT's ARM at GOAL, as
`reachable-p' finds them with TORSO and ALLOWED-COLLISIONS; with
CONFIGURATION (joint states a check found for GOAL), first from it, at its
torso height unless TORSO is already a height, so that the motion does what
the check found possible."
  (let ((checked-torso (cdr (assoc *torso-joint* configuration :test #'string=))))
    (or (and configuration
             (reachable-p robot arm goal :seed configuration
                                         :torso (if (and (eq torso :search) checked-torso) checked-torso torso)
                                         :allowed-collisions allowed-collisions
                                         :attempts 1))
        (reachable-p robot arm goal :torso torso :allowed-collisions allowed-collisions))))

(defun solve-arm-goals (robot goals mode object &optional configurations)
  "Joint states reaching every (arm . goal-pose) of GOALS (poses in the map)
for the btr ROBOT, free of collisions as MODE and OBJECT allow: an alist of
the arms' joints and the torso joint, or NIL and the last arm's failure reason.
CONFIGURATIONS maps arms to the joint states a check found for their goals,
for their solves to start from (see `reach-arm-goal')."
  (let ((last-reason nil))
    (flet ((solve-in-order (ordered)
             (let ((torso :search)
                   (states '()))
               (dolist (entry ordered (append states (list (cons *torso-joint* torso))))
                 (destructuring-bind (arm . goal) entry
                   (multiple-value-bind (solution reason)
                       (reach-arm-goal robot arm goal torso
                                       (arm-allowed-collisions robot arm mode object)
                                       (cdr (assoc arm configurations)))
                     (unless solution
                       (setf last-reason reason)
                       (return nil))
                     (setf torso (cdr (assoc *torso-joint* solution :test #'string=))
                           states (append states (remove *torso-joint* solution
                                                         :key #'car :test #'string=)))))))))
      (let ((solution (or (solve-in-order goals)
                          (and (rest goals) (solve-in-order (reverse goals))))))
        (values solution (unless solution last-reason))))))

(defun tool-pose-properties (robot arms suffix)
  "The motion record properties :<arm>-<SUFFIX> (SUFFIX \"start-pose\" or
\"goal-pose\") of ROBOT's tool frames for ARMS, where they are now."
  (loop for arm in arms
        append (list (intern (string-upcase (format nil "~a-~a" arm suffix)) :keyword)
                     (map-pose (tool-frame-pose robot arm)))))

(defun tool-travel (starts goals)
  "The largest distance between the poses of the lists STARTS and GOALS, pairwise."
  (loop for start in starts for goal in goals maximize (cl-tf:v-dist (cl-tf:origin start) (cl-tf:origin goal))))

(defun set-arm-motion (robot arms joint-states goal-properties)
  "Set the btr ROBOT's JOINT-STATES (moving ARMS and maybe the torso) and end
the current motion with a record of the tools' start poses, GOAL-PROPERTIES
(the goal poses) and the torso's travel, timed by the time model."
  (let* ((before (btr:joint-states robot))
         (torso-start (btr:joint-state robot *torso-joint*))
         (starts (mapcar (lambda (arm) (tool-frame-pose robot arm)) arms))
         (start-properties (tool-pose-properties robot arms "start-pose")))
    (btr:set-robot-state-from-joints joint-states robot)
    (let ((torso-goal (btr:joint-state robot *torso-joint*))
          (reached (mapcar (lambda (arm) (tool-frame-pose robot arm)) arms)))
      (apply #'motion-done
             (arm-motion-duration (tool-travel starts reached)
                                  (joint-distance before (btr:joint-states robot))
                                  (abs (- torso-goal torso-start)))
             (append start-properties goal-properties
                     (list :torso-start torso-start :torso-goal torso-goal))))))

(defun move-tcp (left-pose right-pose collision-mode collision-object
                 &optional left-configuration right-configuration)
  "Move the projected robot's left tool frame to LEFT-POSE and its right one to
RIGHT-POSE (either may be NIL; poses as `ik' takes them), through IK with
collision checks in COLLISION-MODE (:avoid-all, :allow-hand or :allow-all)
with COLLISION-OBJECT; fails with ik-failure when no collision-free
configuration reaches them.  LEFT-CONFIGURATION and RIGHT-CONFIGURATION,
when given, are the joint states (an alist with the torso joint) a check
found reaching the arm's pose: its IK starts there."
  (let* ((robot (projected-robot))
         (designator (motion-context-designator (current-motion)))
         (goals (loop for arm in *arms*
                      for pose in (list left-pose right-pose)
                      when pose
                        collect (progn (check-pose-argument pose (format nil "~(~a~) tool goal" arm))
                                       (cons arm (goal-in-map robot pose)))))
         (goal-properties (loop for (arm . goal) in goals
                                append (list (if (eq arm :left) :left-goal-pose :right-goal-pose)
                                             (map-pose goal)))))
    (unless goals
      (cpl:fail 'common-fail:designator-error
                :designator designator
                :description "A moving-tcp motion needs a left-pose or a right-pose"))
    (unless (member collision-mode *collision-modes*)
      (cpl:fail 'common-fail:designator-error
                :designator designator
                :description (format nil "The collision mode ~s is none of ~{~(~s~)~^, ~}"
                                     collision-mode *collision-modes*)))
    (multiple-value-bind (solution reason)
        (solve-arm-goals robot goals collision-mode (collision-object-name collision-object)
                         (loop for arm in *arms*
                               for configuration in (list left-configuration right-configuration)
                               when configuration collect (cons arm configuration)))
      (unless solution
        (motion-failed 'common-fail:ik-failure
                       :properties goal-properties
                       :pose (getf goal-properties (if (eq (car (first goals)) :left)
                                                       :left-goal-pose
                                                       :right-goal-pose))
                       :description (format nil "No collision-free configuration reaches ~{~(~a~) ~a~^ and ~} (~(~a~))"
                                            (loop for (arm . goal) in goals
                                                  append (list arm (map-pose goal)))
                                            reason)))
      (set-arm-motion robot (mapcar #'car goals) solution goal-properties))))

(defun arm-joint-states (arm states)
  "The joint states alist ARM's STATES stand for: :park, the seven values from
the shoulder out, or an alist of ARM's joints; an error naming what is wrong."
  (cond ((eq states :park) (parked-arm-positions arm))
        ((and (alexandria:proper-list-p states) (= 7 (length states)) (every #'realp states))
         (mapcar #'cons (arm-joint-names arm) states))
        ((and (alexandria:proper-list-p states) (every #'consp states))
         (dolist (entry states states)
           (unless (member (car entry) (arm-joint-names arm) :test #'equal)
             (error "~s is no joint of the ~(~a~) arm; its joints are ~{~a~^, ~}."
                    (car entry) arm (arm-joint-names arm)))))
        (t (error "The ~(~a~) arm's joint states ~s are neither :park, seven values nor an alist of its joints."
                  arm states))))

(defun move-arm-joints (left-states right-states)
  "Set the projected robot's left arm joints to LEFT-STATES and its right ones
to RIGHT-STATES (either may be NIL; see `arm-joint-states'); fails with
manipulation-goal-not-reached, leaving the arms, when the robot would collide."
  (let* ((robot (projected-robot))
         (arms (loop for arm in *arms* for states in (list left-states right-states)
                     when states collect arm))
         (joint-states (loop for arm in *arms* for states in (list left-states right-states)
                             when states append (arm-joint-states arm states))))
    (unless arms
      (cpl:fail 'common-fail:designator-error
                :designator (motion-context-designator (current-motion))
                :description "A moving-arm-joints motion needs left-joint-states or right-joint-states"))
    (let ((before (btr:joint-states robot)))
      (btr:set-robot-state-from-joints joint-states robot)
      (let ((goal-properties (tool-pose-properties robot arms "goal-pose"))
            (collisions (robot-world-collisions robot)))
        (btr:set-robot-state-from-joints before robot)
        (when collisions
          (motion-failed 'common-fail:manipulation-goal-not-reached
                         :properties goal-properties
                         :description (format nil "With the arms at the goal joints the robot collides with ~{~a~^, ~}"
                                              collisions)))
        (set-arm-motion robot arms joint-states goal-properties)))))
