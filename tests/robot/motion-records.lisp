;;;; Tests of src/robot/motion-records.lisp: motions recorded on the task tree, and the poses metrics read off it.

(in-package #:cram-xform.robot.tests)

(def-suite motion-records :in robot :description "Motion records on the task tree.")

(in-suite motion-records)

(defun perform-nodes (tree)
  "The perform goal nodes of TREE, in the order they were added."
  (remove-if-not #'exe:perform-node-p (cpl:flatten-task-tree tree)))

(test every-motion-is-a-node-carrying-its-goal-pose-and-times
  (with-projection (world)
    (go-to 0.5d0 0.6d0)
    (look-at (counter-pose :cup 1.4d0 0.45d0))
    (go-to 0.6d0 0.2d0 0.3d0)
    (let ((nodes (perform-nodes (current-tree)))
          (records (robot:task-tree-motion-records (current-tree))))
      (is (= 3 (length nodes)))
      (is (equal '(:going :looking :going) (mapcar #'robot:motion-record-type records)))
      ;; Each record sits on the node of its motion designator.
      (loop for node in nodes
            for record in records
            do (is (equal (list record) (cpl:task-tree-node-motions node)))
               (is (typep (exe:perform-node-designator node) 'desig:motion-designator))
               (is (eq (robot:motion-record-type record)
                       (desig:desig-prop-value (exe:perform-node-designator node) :type))))
      ;; Times increase from motion to motion, and the nodes carry the same.
      (loop for (record next) on records
            for node in nodes
            do (is (< (robot:motion-record-start-time record) (robot:motion-record-end-time record)))
               (is (= (robot:motion-record-start-time record) (cpl:task-tree-node-started-time node)))
               (is (= (robot:motion-record-end-time record) (cpl:task-tree-node-ended-time node)))
               (when next
                 (is (<= (robot:motion-record-end-time record) (robot:motion-record-start-time next)))))
      (let ((goal (robot:motion-record-property (third records) :base-goal-pose)))
        (is (equal "map" (cl-tf:frame-id goal)))
        (is (cl-tf:pose= (base-pose 0.6d0 0.2d0 0.3d0) goal 1d-9 1d-9))))))

(test navigation-poses-start-where-the-robot-stood-and-skip-failed-motions
  (with-projection (world :robot-pose (base-pose 0.3d0 0.5d0))
    (go-to 0.5d0 0.6d0)
    (signals common-fail:navigation-pose-unreachable (go-to -1d0 1.7d0))
    (go-to 0.6d0 0.2d0)
    (let ((poses (robot:navigation-poses (current-tree))))
      (is (= 3 (length poses)))
      (loop for pose in poses
            for expected in (list (base-pose 0.3d0 0.5d0) (base-pose 0.5d0 0.6d0) (base-pose 0.6d0 0.2d0))
            do (is (cl-tf:pose= expected pose 1d-6 1d-6))))
    (is (= 1 (length (robot:task-tree-motion-records (current-tree) :succeeded nil))))))

(test tool-poses-follow-each-arm-s-moving-tcp-goals
  (with-projection (world :robot-pose (base-pose 0.75d0 0.6d0))
    (let ((start (robot:tool-frame-pose robot:*projected-robot* :right))
          (?first (cl-tf:make-pose (cl-tf:make-3d-vector 1.3d0 0.45d0 1.0d0) (cl-tf:make-identity-rotation)))
          (?second (cl-tf:make-pose (cl-tf:make-3d-vector 1.3d0 0.35d0 1.1d0) (cl-tf:make-identity-rotation))))
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?first)))
      (exe:perform (desig:a motion (type moving-tcp) (right-pose ?second)))
      (let ((poses (robot:tool-poses (current-tree) :right)))
        (is (= 3 (length poses)))
        (is (cl-tf:pose= start (first poses) 1d-6 1d-6))
        (is (cl-tf:pose= ?first (second poses) 1d-9 1d-9))
        (is (cl-tf:pose= ?second (third poses) 1d-9 1d-9)))
      (is (null (robot:tool-poses (current-tree) :left))))))

(cpl:def-top-level-cram-function going-somewhere (x y)
  (robot:with-projected-robot (go-to x y)))

(test a-new-run-forgets-the-motions-of-the-last-one
  (btr:with-new-world (world)
    (robot:spawn-kitchen)
    (robot:spawn-pr2 :pose (base-pose 0.3d0 0.5d0))
    (cpl:with-fresh-task-trees ()
      (going-somewhere 0.5d0 0.6d0)
      (going-somewhere 0.5d0 0.4d0)
      (let ((records (robot:task-tree-motion-records (cpl:get-top-level-task-tree 'going-somewhere))))
        (is (= 1 (length records)))
        (is (cl-tf:pose= (base-pose 0.5d0 0.4d0)
                         (robot:motion-record-property (first records) :base-goal-pose) 1d-9 1d-9))
        ;; Each run has a clock of its own.
        (is (= 0d0 (robot:motion-record-start-time (first records))))))))

(test motion-records-survive-the-execution-trace
  (let ((tree (with-projection (world)
                (go-to 0.5d0 0.6d0)
                (go-to 0.6d0 0.2d0)
                (current-tree))))
    (cram-xform.tests:with-temporary-directory (directory)
      (let* ((file (merge-pathnames "trace.lisp" directory))
             (loaded (cpl:load-task-tree (cpl:save-task-tree tree file))))
        (is (equal (mapcar #'robot:motion-record-start-time (robot:task-tree-motion-records tree))
                   (mapcar #'robot:motion-record-start-time (robot:task-tree-motion-records loaded))))
        (loop for saved in (robot:navigation-poses tree)
              for read in (robot:navigation-poses loaded)
              do (is (cl-tf:pose= saved read 0d0 0d0)))))))
