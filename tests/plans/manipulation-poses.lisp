;;;; Tests of src/plans/manipulation-poses.lisp: grasps an arm reaches, the tool poses of a placement, the held grasp, the lift.

(in-package #:cram-xform.plans.tests)

(def-suite manipulation-poses :in plans :description "Where the gripper goes.")

(in-suite manipulation-poses)

(test placing-tool-poses-go-above-the-place-to-it-and-back-along-the-approach
  (let* ((offset (cl-tf:make-pose (cl-tf:make-3d-vector 0.1d0 0 0) (cl-tf:make-identity-rotation)))
         (target (cl-tf:make-pose (cl-tf:make-3d-vector 1 2 1) (cl-tf:make-identity-rotation))))
    (destructuring-bind (above place retract) (pp-plans:placing-tool-poses target offset)
      ;; The object 0.1 ahead of the tool along its x: the tool stands 0.1 behind the target.
      (is (cl-tf:v= (cl-tf:make-3d-vector 0.9d0 2 1) (cl-tf:origin place) 1d-9))
      (is (cl-tf:v= (cl-tf:make-3d-vector 0.9d0 2 (+ 1 cram-xform.robot:*lift-distance*))
                    (cl-tf:origin above) 1d-9))
      (is (cl-tf:v= (cl-tf:make-3d-vector (- 0.9d0 cram-xform.robot:*pre-grasp-distance*) 2 1)
                    (cl-tf:origin retract) 1d-9)))))

(test the-pre-grasp-opening-is-a-little-wider-than-the-object-held
  (is (= (+ (cram-xform.robot:grasp-gripper-opening :tray :rim) pp-plans:*pre-grasp-opening-margin*)
         (pp-plans:pre-grasp-opening :tray :rim)))
  (is (= cram-xform.robot:*gripper-open-position* (pp-plans:pre-grasp-opening :cup :front))))

(test a-cup-in-front-of-the-robot-is-taken-from-the-side-first
  (with-plan-world (:counter)
    (let ((robot (the-robot)))
      (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 0.9d0 0d0)
                                              (cl-tf:make-identity-rotation)))
      (multiple-value-bind (arm grasp) (pp-plans:feasible-grasp robot (world-object :cup-1) '(:right :left))
        (is (member arm '(:right :left)))
        (is (eq :front grasp)))
      ;; Out of reach from the corridor's far side.
      (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:make-3d-vector -0.3d0 0.9d0 0d0)
                                              (cl-tf:make-identity-rotation)))
      (is (null (pp-plans:feasible-grasp robot (world-object :cup-1) '(:right :left)))))))

(test a-feasible-grasp-comes-with-the-configurations-it-was-found-with
  (with-plan-world (:counter)
    (let ((robot (the-robot))
          (cup (world-object :cup-1)))
      (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 0.9d0 0d0)
                                              (cl-tf:make-identity-rotation)))
      (multiple-value-bind (arm grasp configurations) (pp-plans:feasible-grasp robot cup '(:right))
        (is (eq :right arm))
        (is (= 3 (length configurations)))
        ;; They put the tool at the pre-grasp, grasp and lift poses, for the
        ;; picking-up motions to start from.
        (loop for configuration in configurations
              for pose in (cram-xform.robot:grasp-poses :cup grasp (btr:pose cup))
              do (is (< (cl-tf:v-dist (cl-tf:origin pose)
                                      (cl-tf:origin (cram-xform.robot:tool-frame-pose
                                                     robot arm :joint-positions configuration)))
                        1d-3)))))))

(test the-held-grasp-is-read-off-how-the-gripper-holds-the-object
  (with-plan-world (:counter)
    (let* ((robot (the-robot))
           (cup (world-object :cup-1))
           (grasp-pose (cram-xform.robot:object-relative->map (btr:pose cup)
                                                               (cram-xform.robot:grasp-pose :cup :top))))
      (setf (btr:pose robot) (cl-tf:make-pose (cl-tf:make-3d-vector 0.75d0 0.9d0 0d0)
                                              (cl-tf:make-identity-rotation)))
      (let ((solution (cram-xform.robot:reachable-p robot :right grasp-pose :torso :search
                                                    :allowed-collisions '((t t)))))
        (is (not (null solution)))
        (btr:set-robot-state-from-joints solution robot)
        (cram-xform.robot:hold-object robot :right cup)
        (is (eq :top (pp-plans:held-grasp robot :right cup)))
        (cram-xform.robot:release-object robot :right)))))

(test turning-half-round-keeps-the-place-and-turns-about-the-vertical
  (let* ((pose (cl-tf:make-pose (cl-tf:make-3d-vector 1 2 3) (cl-tf:euler->quaternion :az 0.3d0)))
         (turned (pp-plans:turned-half-round pose)))
    (is (cl-tf:v= (cl-tf:origin pose) (cl-tf:origin turned) 1d-12))
    (is (< (abs (- pi (cl-tf:angle-between-quaternions (cl-tf:orientation pose) (cl-tf:orientation turned))))
           1d-9))))
