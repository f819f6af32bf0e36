;;;; Tests of the scenario experiments: rule names and variants, transformed plans from a recorded run, samples of real scenario runs.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test rules-are-named-without-their-rule-and-joined-into-variants
  (is (equal '(plt:both-hands-rule plt:environment-rule)
             (cram-xform.evaluation:parse-rules "both-hands, environment")))
  (is (equal '(plt:tray-rule) (cram-xform.evaluation:parse-rules '("TRAY-RULE"))))
  (is (equal '(plt:both-hands-rule plt:environment-rule)
             (cram-xform.evaluation:parse-rules "both-hands+environment")))
  (is (null (cram-xform.evaluation:parse-rules "none")))
  (is (null (cram-xform.evaluation:parse-rules "")))
  (is (null (cram-xform.evaluation:parse-rules '())))
  (is (string= "original" (cram-xform.evaluation:variant-name '())))
  (is (string= "both-hands+environment"
               (cram-xform.evaluation:variant-name '(plt:both-hands-rule plt:environment-rule))))
  (is (equal '(plt:both-hands-rule plt:environment-rule)
             (cram-xform.evaluation:variant-rules "both-hands+environment")))
  (is (null (cram-xform.evaluation:variant-rules "original")))
  (let ((condition (handler-case (cram-xform.evaluation:parse-rules "both-feet")
                     (cram-xform.evaluation:experiment-error (condition) condition))))
    (is (typep condition 'cram-xform.evaluation:experiment-error))
    (is (search "both-feet" (princ-to-string condition)))
    (is (search "both-hands" (princ-to-string condition))))
  (signals cram-xform.evaluation:experiment-error
    (cram-xform.evaluation:parse-rules "tray,tray-rule")))

(test a-scenario-experiment-has-the-thesis-samples-and-its-variants
  (let ((experiment (cram-xform.evaluation:scenario-experiment
                     :scenario 1 :items 4 :variants '("tray" "original" "both-hands"))))
    (is (string= "scenario-1-4" (cram-xform.evaluation:experiment-name experiment)))
    (is (equal '("original" "tray" "both-hands") (cram-xform.evaluation:experiment-variants experiment)))
    (is (equal (alexandria:iota 200 :start 1) (cram-xform.evaluation:experiment-seeds experiment)))
    (is (equal '(cram-xform.evaluation:scenario-experiment :scenario 1 :items 4
                 :variants ("tray" "original" "both-hands"))
               (cram-xform.evaluation:experiment-recipe experiment))))
  (let ((experiment (cram-xform.evaluation:scenario-experiment :scenario 2 :seed 5
                                                               :variants '("original" "environment"))))
    (is (string= "scenario-2" (cram-xform.evaluation:experiment-name experiment)))
    (is (equal (alexandria:iota 50 :start 5) (cram-xform.evaluation:experiment-seeds experiment))))
  (is (equal '(3 4 9) (cram-xform.evaluation:experiment-seeds
                       (cram-xform.evaluation:scenario-experiment :scenario 3 :seeds '(3 4 9)))))
  (signals cram-xform.evaluation:experiment-error
    (cram-xform.evaluation:scenario-experiment :scenario 1 :items 5))
  (signals cram-xform.evaluation:experiment-error
    (cram-xform.evaluation:scenario-experiment :scenario 4))
  (signals cram-xform.evaluation:experiment-error
    (cram-xform.evaluation:scenario-experiment :scenario 2 :variants '("original" "juggling"))))

(test the-metrics-of-a-scenario-run-are-those-of-its-tree
  (let* ((run (cram-xform.scenarios:run-scenario 1 :items 2 :seed 4))
         (metrics (cram-xform.evaluation:scenario-run-metrics run)))
    (is (close-p (cram-xform.scenarios:scenario-run-navigation-distance run)
                 (getf metrics :navigation-distance) 1d-9))
    (is (close-p (cram-xform.scenarios:scenario-run-duration run) (getf metrics :duration) 1d-9))
    (is (plusp (getf metrics :gripper-distance)))
    (is (close-p (+ (getf metrics :navigation-distance) (getf metrics :gripper-distance))
                 (getf metrics :total-distance) 1d-9))
    ;; Two transports, each a fetching and a delivering at least.
    (is (<= 6 (getf metrics :actions)))
    (is (eq (cram-xform.scenarios:scenario-run-succeeded-p run) (getf metrics :goal-reached)))
    (is (eq (null (cram-xform.evaluation:scenario-run-note run))
            (cram-xform.scenarios:scenario-run-succeeded-p run)))
    (is (zerop (getf metrics :container-work)))))

(test a-transformed-plan-is-the-recorded-run-with-the-rules-applied
  (let* ((scenario (cram-xform.scenarios:thesis-scenario 1 :items 2))
         (run (cram-xform.evaluation:record-original-run scenario 0))
         (applied '())
         (tree (cram-xform.evaluation:transform-recorded-run
                scenario run '(plt:both-hands-rule)
                :on-application (lambda (rule application tree)
                                  (declare (ignore tree))
                                  (push (list rule (plt:rule-application-rule application)) applied)))))
    (is (eq tree (cram-xform.scenarios:scenario-run-task-tree run)))
    ;; Two transports from the sink counter: the rule applies once.
    (is (equal '((plt:both-hands-rule plt:both-hands-rule)) applied))
    (let ((transformed (cram-xform.scenarios:run-scenario scenario :seed 1 :task-tree tree)))
      (is (eq tree (cram-xform.scenarios:scenario-run-task-tree transformed)))))
  (let ((condition (handler-case
                       (let ((scenario (cram-xform.scenarios:thesis-scenario 2)))
                         (cram-xform.evaluation:transform-recorded-run
                          scenario (cram-xform.evaluation:record-original-run scenario 0)
                          '(plt:both-hands-rule)))
                     (cram-xform.evaluation:experiment-error (condition) condition))))
    (is (typep condition 'cram-xform.evaluation:experiment-error))
    (is (search "both-hands does not apply" (princ-to-string condition)))))

(test a-transformed-plan-gives-each-seed-the-same-run-in-any-order
  (flet ((metrics (seeds)
           (let ((experiment (cram-xform.evaluation:scenario-experiment
                              :scenario 1 :items 2 :variants '("original" "both-hands")
                              :seeds '(1 2 3))))
             (cram-xform.evaluation:run-setup experiment)
             (mapcar (lambda (seed)
                       (cons seed (cram-xform.evaluation:run-metrics
                                   (cram-xform.evaluation:run-sample experiment "both-hands" seed))))
                     seeds))))
    (let ((forwards (metrics '(1 2 3)))
          (backwards (metrics '(3 2 1 3))))
      (is (equal (assoc 1 forwards) (assoc 1 backwards)))
      (is (equal (assoc 2 forwards) (assoc 2 backwards)))
      (is (equal (assoc 3 forwards) (assoc 3 backwards)))
      (is (equal (assoc 3 backwards) (assoc 3 (reverse backwards))))
      (is (not (equal (cdr (assoc 1 forwards)) (cdr (assoc 2 forwards))))))))
