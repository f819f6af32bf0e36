;;;; Forward and inverse kinematics of the PR2's arms in the map frame, with optional torso search.

(in-package #:cram-xform.robot)

(defparameter *ik-attempts* 20
  "How many starts an IK solve makes: the seed, then random configurations.")

(defparameter *torso-search-step* 0.05d0
  "The spacing of the torso heights a torso search tries.")

(defun robot-link-transform (robot link-name &optional (positions (robot-joint-positions robot)))
  "The transform from the map to ROBOT's link LINK-NAME for the joint POSITIONS
(by default ROBOT's own), by forward kinematics."
  (let* ((model (pr2-kinematic-model))
         (poses (ffi:compute-link-poses model positions)))
    (cl-tf:transform*
     (cl-tf:pose->transform (robot-base-pose robot))
     (cl-tf:pose->transform (pose-vector->pose poses (* 7 (ffi:kinematic-link-index model link-name)))))))

(defun robot-link-pose (robot link-name &key joint-positions)
  "The pose in the map of ROBOT's link LINK-NAME, for ROBOT's joint positions or
for JOINT-POSITIONS (an alist of (joint-name . value) overriding them)."
  (let ((positions (robot-joint-positions robot))
        (model (pr2-kinematic-model)))
    (loop for (name . value) in joint-positions
          do (setf (aref positions (ffi:kinematic-variable-index model name))
                   (coerce value 'double-float)))
    (cl-tf:transform->pose (robot-link-transform robot link-name positions))))

(defun tool-frame-pose (robot arm &key joint-positions)
  "The pose in the map of ARM's tool frame, as `robot-link-pose' computes it."
  (robot-link-pose robot (tool-frame arm) :joint-positions joint-positions))

(defun arm-joint-positions (robot arm)
  "ARM's joint values on ROBOT as an alist (joint-name . value), shoulder first."
  (mapcar (lambda (name) (cons name (robot-joint-position robot name))) (arm-joint-names arm)))

(defun goal-in-map (robot goal-pose)
  "GOAL-POSE in the map frame: a plain pose is taken to be in the map already, a
stamped pose may be in the map (\"map\" or \"\") or in a frame of ROBOT."
  (if (typep goal-pose 'cl-tf:pose-stamped)
      (let ((frame (cl-tf:frame-id goal-pose)))
        (if (member frame '("map" "/map" "") :test #'string=)
            (cl-tf:pose-stamped->pose goal-pose)
            (progn
              (unless (ffi:kinematic-link-index (pr2-kinematic-model) frame :errorp nil)
                (error "The goal pose's frame ~s is neither the map nor a link of the PR2."
                       frame))
              (cl-tf:transform-pose (robot-link-transform robot frame)
                                    (cl-tf:pose-stamped->pose goal-pose)))))
      goal-pose))

(defun torso-base-transform (robot torso-height)
  "The transform from the map to ROBOT's torso link with the torso at TORSO-HEIGHT."
  (cl-tf:transform*
   (cl-tf:pose->transform (robot-base-pose robot))
   (cl-tf:pose->transform
    (pose-vector->pose (ffi:chain-tip-pose (torso-chain) (list torso-height))))))

(defun torso-heights-to-try (torso current)
  "The torso heights an IK solve tries for the :torso argument TORSO, ROBOT's
torso being at CURRENT: one height, or for :search the current one and then the
others of the range, nearest first."
  (multiple-value-bind (lower upper) (torso-limits)
    (flet ((clamp (height) (max lower (min upper (coerce height 'double-float)))))
      (cond ((null torso) (list (clamp current)))
            ((realp torso) (list (clamp torso)))
            ((eq torso :search)
             (let ((grid (loop for height from lower to (+ upper 1d-9) by *torso-search-step*
                               collect (clamp height))))
               (cons (clamp current)
                     (sort (remove-if (lambda (height) (< (abs (- height current)) 1d-6)) grid)
                           #'< :key (lambda (height) (abs (- height current)))))))
            (t (error "The :torso argument ~s is neither NIL, a height nor :search." torso))))))

(defun seed-vector (robot arm seed)
  "The seed of an IK solve for ARM: SEED (an alist by joint name, or a sequence
of the seven values) or ROBOT's current arm configuration."
  (ffi:double-vector
   (cond ((null seed) (mapcar #'cdr (arm-joint-positions robot arm)))
         ((and (consp seed) (consp (first seed)))
          (mapcar (lambda (name)
                    (let ((entry (assoc name seed :test #'string=)))
                      (if entry (cdr entry) (robot-joint-position robot name))))
                  (arm-joint-names arm)))
         (t seed))
   7))

(defun combine-failure-reasons (reasons)
  "The reason to give for an IK search whose solves failed for REASONS: limits
matter most, then non-convergence; out of reach only when every solve was."
  (cond ((member :joint-limits reasons) :joint-limits)
        ((member :not-converged reasons) :not-converged)
        (t :out-of-reach)))

(defun ik (robot arm goal-pose &key seed torso (attempts *ik-attempts*))
  "Joint values that put ARM's tool frame at GOAL-POSE (a cl-tf pose in the map,
or a pose-stamped in the map or a frame of ROBOT), for ROBOT standing where it
stands.  SEED (an alist or seven values) starts the search, by default ROBOT's
current arm; restarts draw their random seed from `*random-state*'.  TORSO is
NIL (ROBOT's torso height), a height, or :search to try other heights when the
current one fails.  Returns an alist of the seven arm joints and the torso
joint, NIL and a plist of :attempts, :iterations, :position-error and
:orientation-error; or, failing, NIL, the reason (:out-of-reach, :joint-limits
or :not-converged) and that plist for the last solve."
  (let* ((chain (arm-chain arm))
         (goal (goal-in-map robot goal-pose))
         (seed (seed-vector robot arm seed))
         (reasons '())
         (last-info '()))
    (dolist (height (torso-heights-to-try torso (robot-joint-position robot *torso-joint*)))
      (let ((goal-in-torso (cl-tf:transform-pose
                            (cl-tf:transform-inv (torso-base-transform robot height)) goal)))
        (multiple-value-bind (positions outcome info)
            (ffi:solve-chain-ik chain (pose->pose-vector goal-in-torso) seed
                                :attempts attempts :random-seed (random (expt 2 62)))
          (when (eq outcome :solved)
            (return-from ik
              (values (append (mapcar #'cons (arm-joint-names arm) (coerce positions 'list))
                              (list (cons *torso-joint* height)))
                      nil info)))
          (push outcome reasons)
          (setf last-info info))))
    (values nil (combine-failure-reasons reasons) last-info)))
