;;;; Reachability: IK solutions for an arm that also leave the robot free of collisions in its world.

(in-package #:cram-xform.robot)

(defparameter *collision-free-attempts* 5
  "How many IK solutions `reachable-p' tries before it gives up on collisions:
the PR2's arms are redundant, so another seed may find another elbow.")

(defun call-with-joint-states (robot joint-states function)
  "Call FUNCTION with the btr ROBOT's joints set to JOINT-STATES (an alist), and
put them back afterwards."
  (let ((saved (btr:joint-states robot)))
    (btr:set-robot-state-from-joints joint-states robot)
    (unwind-protect (funcall function)
      (btr:set-robot-state-from-joints saved robot))))

(defmacro with-joint-states ((robot joint-states) &body body)
  "Run BODY with the btr ROBOT's joints at JOINT-STATES, restored afterwards."
  `(call-with-joint-states ,robot ,joint-states (lambda () ,@body)))

(defun random-arm-seed (arm)
  "Random joint values within the limits for ARM, as a double-vector."
  (let ((model (pr2-kinematic-model)))
    (ffi:double-vector
     (mapcar (lambda (name)
               (let ((index (ffi:kinematic-variable-index model name)))
                 (if (= 1 (sbit (ffi:kinematic-model-continuous model) index))
                     (- (random (* 2 pi)) pi)
                     (let ((lower (aref (ffi:kinematic-model-lower-limits model) index))
                           (upper (aref (ffi:kinematic-model-upper-limits model) index)))
                       (+ lower (random (- upper lower)))))))
             (arm-joint-names arm)))))

(defun configuration-collisions (robot joint-states &key allowed-collisions (world (btr:world robot)))
  "The collisions of the btr ROBOT, and of the objects it carries (held, or
on a held tray), with the other objects of WORLD when its joints are at
JOINT-STATES: lists (robot-link object object-link) and (carried-object
object NIL), leaving out what ALLOWED-COLLISIONS allows: its entries
(robot-link object-name object-link) as btr:robot-collisions reads them,
and (carried-object-name object-name) for carried objects (T in either
place for any)."
  (with-joint-states (robot joint-states)
    (let ((attached (mapcar (lambda (name) (btr:find-object name world))
                            (btr:attached-objects robot))))
      (append (remove-if (lambda (collision) (member (second collision) attached))
                         (btr:robot-collisions robot :allowed-collisions allowed-collisions
                                                     :world world))
              (loop for (carried other) in (carried-object-collisions robot)
                    unless (allowed-carried-collision-p allowed-collisions carried other)
                      collect (list carried other nil))))))

(defun reachable-p (robot arm goal-pose &key seed torso allowed-collisions
                                          (attempts *collision-free-attempts*))
  "Joint states that put ARM's tool frame at GOAL-POSE (as `ik' takes it) with the
btr ROBOT touching nothing in its world but what ALLOWED-COLLISIONS allows.
Tries up to ATTEMPTS IK solutions, the first from SEED (or ROBOT's arm), the
others from random seeds.  Returns the joint states (an alist of the arm and
torso joints) and NIL; or NIL, the reason (:out-of-reach, :joint-limits,
:not-converged or :collision) and, for :collision, the last collisions found."
  (let ((collisions '()))
    (dotimes (attempt attempts)
      (multiple-value-bind (solution reason)
          (ik robot arm goal-pose :seed (if (zerop attempt) seed (random-arm-seed arm))
                                  :torso torso)
        (unless solution
          (return-from reachable-p (values nil reason)))
        (setf collisions (configuration-collisions robot solution
                                                   :allowed-collisions allowed-collisions))
        (unless collisions
          (return-from reachable-p (values solution nil)))))
    (values nil :collision collisions)))

(defun gripper-allowed-collisions (arm object)
  "Allowed collisions letting ARM's gripper links touch OBJECT (an object or a
name), and OBJECT, when it is held, touch anything: it is the object being
grasped, lifted or put down, which touches what it stands on.  The other
objects the robot carries may touch nothing."
  (let ((name (if (symbolp object) object (btr:name object))))
    (cons (list name t)
          (mapcar (lambda (link) (list link name)) (gripper-links arm)))))

(defun grasp-configurations (robot arm type grasp object-pose &key object torso)
  "The joint states taking ARM's tool frame through the pre-grasp, grasp and
lift poses of GRASP for an object of TYPE at OBJECT-POSE (see `grasp-poses'),
each free of collisions; at the grasp and lift poses the gripper may touch
OBJECT (its btr object or name, when it is in the world).  TORSO is as `ik'
takes it for the pre-grasp pose; the others keep the torso height found there.
Returns the three joint state alists and NIL; or NIL, the reason, the pose that
failed (:pre-grasp, :grasp or :lift) and the collisions for :collision."
  (let ((allowed (and object (gripper-allowed-collisions arm object)))
        (seed nil)
        (configurations '()))
    (loop for pose in (grasp-poses type grasp object-pose)
          for stage in '(:pre-grasp :grasp :lift)
          do (multiple-value-bind (solution reason collisions)
                 (reachable-p robot arm pose
                              :seed seed :torso torso
                              :allowed-collisions (unless (eq stage :pre-grasp) allowed))
               (unless solution
                 (return-from grasp-configurations (values nil reason stage collisions)))
               (push solution configurations)
               (setf seed (remove *torso-joint* solution :key #'car :test #'string=)
                     torso (cdr (assoc *torso-joint* solution :test #'string=)))))
    (values (nreverse configurations) nil)))
