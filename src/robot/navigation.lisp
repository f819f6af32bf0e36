;;;; The navigation process module: going to a base pose, if the robot and what it carries fit there.

(in-package #:cram-xform.robot)

(def-process-module navigation (move-base)
  "Carries out going motions: teleports the base to its goal pose.")

(defun planar-base-pose (pose)
  "POSE (in the map) put on the floor: its x and y, z 0, and only its turn about z."
  (let ((origin (cl-tf:origin pose))
        (q (cl-tf:orientation pose)))
    (cl-tf:make-pose (cl-tf:make-3d-vector (cl-tf:x origin) (cl-tf:y origin) 0d0)
                     (cl-tf:axis-angle->quaternion
                      (cl-tf:make-3d-vector 0 0 1)
                      (atan (* 2 (+ (* (cl-tf:w q) (cl-tf:z q)) (* (cl-tf:x q) (cl-tf:y q))))
                            (- 1 (* 2 (+ (expt (cl-tf:y q) 2) (expt (cl-tf:z q) 2)))))))))

(defun check-pose-argument (pose what)
  "Signal a designator error unless POSE is a cl-tf pose; WHAT names it."
  (unless (typep pose 'cl-tf:pose)
    (cpl:fail 'common-fail:designator-error
              :designator (motion-context-designator (current-motion))
              :description (format nil "The ~a ~s is not a cl-tf pose" what pose))))

(defun carried-objects-collide-at-p (robot base-pose)
  "True when the objects ROBOT carries (see `carried-objects') would collide
with the rest of its world were its base at BASE-POSE (in the map, on the
floor), its joints as they are; ROBOT stays where it stands.  A going motion
that fails tells no more than that the robot collides there; this tells
whether what it carries is in the way."
  (let ((start (btr:pose robot)))
    (setf (btr:pose robot) base-pose)
    (unwind-protect (and (carried-object-collisions robot) t)
      (setf (btr:pose robot) start))))

(defun move-base (pose)
  "Put the projected robot's base at POSE (a pose-stamped in the map or in a
frame of the robot, or a pose in the map), flattened onto the floor, when the
robot and what it carries collide with nothing there but the floor; else put
it back and fail with navigation-pose-in-collision (a
navigation-pose-unreachable)."
  (check-pose-argument pose "base goal pose")
  (let* ((robot (projected-robot))
         (start (btr:pose robot))
         (goal (planar-base-pose (goal-in-map robot pose))))
    (setf (btr:pose robot) goal)
    (let ((collisions (robot-world-collisions robot)))
      (when collisions
        (setf (btr:pose robot) start)
        (motion-failed 'common-fail:navigation-pose-in-collision
                       :properties (list :base-goal-pose (map-pose goal))
                       :pose (map-pose goal)
                       :description (format nil "At the base pose ~a the robot collides with ~{~a~^, ~}"
                                            (map-pose goal) collisions))))
    (motion-done (base-motion-duration start goal)
                 :base-start-pose (map-pose start) :base-goal-pose (map-pose goal))))
