;;;; Tests of scenarios/scenario-run.lisp: a run from the saved world with a seed, its tree, goal check and pictures.

(in-package #:cram-xform.scenarios.tests)

(def-suite scenario-run :in scenarios :description "Running scenarios.")

(in-suite scenario-run)

(test a-seed-reproduces-a-run-exactly
  (let ((first (cram-xform.scenarios:run-scenario 1 :seed 7))
        (again (cram-xform.scenarios:run-scenario 1 :seed 7)))
    (is (= (cram-xform.scenarios:scenario-run-navigation-distance first)
           (cram-xform.scenarios:scenario-run-navigation-distance again)))
    (is (= (cram-xform.scenarios:scenario-run-duration first)
           (cram-xform.scenarios:scenario-run-duration again)))
    (is (equal (top-level-outline first 3) (top-level-outline again 3)))))

(test a-run-has-a-tree-of-its-own-that-nothing-else-keeps
  (let ((run (cram-xform.scenarios:run-scenario 1 :seed 2 :items 2)))
    (is (cpl:task-tree-p (cram-xform.scenarios:scenario-run-task-tree run)))
    (is (eq 'cram-xform.scenarios:scenario-1
            (cpl:task-tree-name (cram-xform.scenarios:scenario-run-task-tree run))))
    (is (not (member 'cram-xform.scenarios:scenario-1 (cpl:top-level-task-tree-names))))))

(defun weak-run-tree (seed)
  "A weak pointer to the task tree of a run of scenario 1 with two items and SEED."
  (trivial-garbage:make-weak-pointer
   (cram-xform.scenarios:scenario-run-task-tree (cram-xform.scenarios:run-scenario 1 :seed seed :items 2))))

(test the-tree-of-a-run-is-garbage-once-the-run-is-dropped
  (let ((pointers (loop for seed from 1 to 3 collect (weak-run-tree seed))))
    (sb-ext:gc :full t)
    ;; One may linger in a stale stack slot; kept trees would all be there.
    (is (<= (count-if #'trivial-garbage:weak-pointer-value pointers) 1))))

(test a-removed-object-makes-the-run-report-a-failed-fetch
  (let ((run (cram-xform.scenarios:run-scenario
              1 :seed 1 :before-run (lambda (world) (btr:remove-object world :milk-1)))))
    (is (typep (cram-xform.scenarios:scenario-run-failure run) 'common-fail:object-nowhere-to-be-found))
    (is (not (cram-xform.scenarios:scenario-run-succeeded-p run)))
    (is (equal '(:fetching) (mapcar #'car (cram-xform.scenarios:scenario-run-failed-actions run))))
    (is (eq :milk (desig:desig-prop-value
                   (desig:desig-prop-value (cdr (first (cram-xform.scenarios:scenario-run-failed-actions run)))
                                           :object)
                   :type)))
    ;; The objects before the milk were transported; the milk's run ended there.
    (is (member :milk-1 (cram-xform.scenarios:goal-check-failed-objects
                         (cram-xform.scenarios:scenario-run-goal-check run))))
    (is (not (member :spoon-1 (cram-xform.scenarios:goal-check-failed-objects
                               (cram-xform.scenarios:scenario-run-goal-check run)))))))

(test a-run-in-a-given-tree-follows-its-code-replacements
  (let* ((first (cram-xform.scenarios:run-scenario 1 :seed 3 :items 2))
         (tree (cram-xform.scenarios:scenario-run-task-tree first))
         (transports (cpl:task-tree-node-children (first (cpl:task-tree-node-children tree))))
         (replaced nil))
    ;; The second transport is replaced by code that only notes it ran.
    (cpl:replace-task-code '(skip-it) (lambda (&rest arguments)
                                        (declare (ignore arguments))
                                        (setf replaced t))
                           (cpl:task-tree-node-path (second transports)) tree)
    (let ((again (cram-xform.scenarios:run-scenario 1 :seed 3 :items 2 :task-tree tree)))
      (is (eq tree (cram-xform.scenarios:scenario-run-task-tree again)))
      (is-true replaced)
      (is (equal '(:milk-1) (cram-xform.scenarios:goal-check-failed-objects
                             (cram-xform.scenarios:scenario-run-goal-check again)))))))

(test a-run-asked-for-pictures-writes-the-kitchen-at-the-start-and-the-end
  (cram-xform.tests:with-temporary-directory (directory)
    (let* ((run (cram-xform.scenarios:run-scenario 1 :seed 1 :items 2 :pictures-directory directory))
           (pictures (cram-xform.scenarios:scenario-run-pictures run)))
      (is (probe-file (getf pictures :start)))
      (is (probe-file (getf pictures :end)))
      (is (search "scenario-1-2-seed-1-end" (namestring (getf pictures :end)))))))
