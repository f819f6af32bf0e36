;;;; Tests of src/robot/process-modules.lisp: motion designators reach the running process module that takes them.

(in-package #:cram-xform.robot.tests)

(def-suite process-modules :in robot :description "Process modules and performing motions.")

(in-suite process-modules)

(test each-motion-type-has-its-process-module
  (loop for (type module) in '((:going robot::navigation) (:moving-torso robot::torso)
                               (:looking robot::ptu) (:detecting robot::perception)
                               (:opening-gripper robot::grippers) (:closing-gripper robot::grippers)
                               (:gripping robot::grippers) (:moving-tcp robot::arms)
                               (:moving-arm-joints robot::arms)
                               (:moving-environment-joint robot::environment-manipulation))
        do (is (equal (list module)
                      (robot:matching-process-modules
                       (desig:make-designator :motion `((:type ,type))))))
           (is (member module robot:*projection-process-modules*))))

(test a-motion-needs-a-running-process-module
  (btr:with-new-world (world)
    (robot:spawn-kitchen)
    (let ((robot (robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0)))
          (?pose (base-pose 0.5d0 0.5d0)))
      (signals common-fail:designator-error
        (exe:perform (desig:a motion (type going) (pose ?pose))))
      (robot:with-projected-robot
        (robot:with-process-modules-running ('robot::ptu)
          (signals common-fail:designator-error
            (exe:perform (desig:a motion (type going) (pose ?pose)))))
        (is (cl-tf:pose= (base-pose 0.3d0 0.5d0) (btr:pose robot) 0d0 0d0))
        (exe:perform (desig:a motion (type going) (pose ?pose)))
        (is (cl-tf:pose= ?pose (btr:pose robot) 1d-9 1d-9))))))

(test a-motion-no-grounding-takes-is-a-designator-error
  (with-projection (world)
    (signals common-fail:designator-error (exe:perform (desig:a motion (type flying))))
    ;; A going motion without a pose has no grounding either.
    (signals common-fail:designator-error (exe:perform (desig:a motion (type going))))
    (signals common-fail:designator-error (exe:perform (desig:a motion (type going) (pose 3))))))

(test the-motion-node-holds-the-referenced-designator
  (with-projection (world)
    (let ((?pose (base-pose 0.5d0 0.5d0)))
      (let ((designator (desig:a motion (type going) (pose ?pose))))
        (exe:perform designator)
        (let ((node (find-if #'exe:perform-node-p (cpl:flatten-task-tree (current-tree)))))
          (is (eq designator (exe:perform-node-designator node)))
          (is (desig:effective designator))
          (is (equal `(robot:move-base ,?pose) (desig:reference designator)))
          (is (eq :succeeded (cpl:task-tree-node-status node))))))))
