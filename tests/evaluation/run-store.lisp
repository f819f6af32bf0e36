;;;; Tests of the SQLite run store: recording, resuming, never twice, merging.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(defun stored-run (variant seed &rest metrics)
  "A succeeded run of the experiment \"walks\" with METRICS."
  (cram-xform.evaluation:make-run :experiment-name "walks" :variant variant :seed seed
                                  :status :succeeded :wall-seconds 0.25d0 :metrics metrics
                                  :worker "here:1"))

(test a-recorded-run-comes-back-with-its-metrics
  (cram-xform.tests:with-temporary-directory (directory)
    (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
      (is (cram-xform.evaluation:record-run
           store (stored-run "original" 3 :navigation-distance 12.5d0 :actions 7 :error 0)))
      (let ((run (first (cram-xform.evaluation:stored-runs store "walks"))))
        (is (string= "original" (cram-xform.evaluation:run-variant run)))
        (is (= 3 (cram-xform.evaluation:run-seed run)))
        (is (eq :succeeded (cram-xform.evaluation:run-status run)))
        (is (= 0.25d0 (cram-xform.evaluation:run-wall-seconds run)))
        (is (string= "here:1" (cram-xform.evaluation:run-worker run)))
        ;; Integers stay integers, doubles stay doubles, in the order given.
        (is (equal '(:navigation-distance 12.5d0 :actions 7 :error 0)
                   (cram-xform.evaluation:run-metrics run)))))))

(test a-failed-run-keeps-its-failure
  (cram-xform.tests:with-temporary-directory (directory)
    (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
      (cram-xform.evaluation:record-run
       store (cram-xform.evaluation:make-run :experiment-name "walks" :variant "original"
                                             :seed 1 :status :failed :failure "it, \"slipped\""))
      (let ((run (first (cram-xform.evaluation:stored-runs store "walks"))))
        (is (eq :failed (cram-xform.evaluation:run-status run)))
        (is (string= "it, \"slipped\"" (cram-xform.evaluation:run-failure run)))))))

(test a-run-is-never-stored-twice
  (cram-xform.tests:with-temporary-directory (directory)
    (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
      (is (cram-xform.evaluation:record-run store (stored-run "original" 1 :actions 1)))
      (is (not (cram-xform.evaluation:record-run store (stored-run "original" 1 :actions 2))))
      (is (= 1 (cram-xform.evaluation:count-runs store "walks")))
      (is (equal '(:actions 1)
                 (cram-xform.evaluation:run-metrics
                  (first (cram-xform.evaluation:stored-runs store "walks"))))))))

(test the-store-tells-which-seeds-are-done-and-survives-reopening
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((path (merge-pathnames "runs.sqlite" directory)))
      (cram-xform.evaluation:with-run-store (store path)
        (dolist (seed '(5 2 9))
          (cram-xform.evaluation:record-run store (stored-run "original" seed :actions seed)))
        (cram-xform.evaluation:record-run store (stored-run "transformed" 2 :actions 1)))
      (cram-xform.evaluation:with-run-store (store path)
        (is (equal '(2 5 9) (cram-xform.evaluation:completed-seeds store "walks" "original")))
        (is (equal '(2) (cram-xform.evaluation:completed-seeds store "walks" "transformed")))
        (is (null (cram-xform.evaluation:completed-seeds store "other" "original")))
        (is (= 3 (cram-xform.evaluation:count-runs store "walks" "original")))))))

(test stored-runs-come-in-variant-then-seed-order
  (cram-xform.tests:with-temporary-directory (directory)
    (cram-xform.evaluation:with-run-store (store (merge-pathnames "runs.sqlite" directory))
      (loop for (variant seed) in '(("transformed" 2) ("original" 2) ("transformed" 1)
                                    ("original" 1) ("extra" 1))
            do (cram-xform.evaluation:record-run store (stored-run variant seed)))
      (flet ((keys (runs) (mapcar (lambda (run) (list (cram-xform.evaluation:run-variant run)
                                                      (cram-xform.evaluation:run-seed run)))
                                  runs)))
        (is (equal '(("transformed" 1) ("original" 1))
                   (keys (cram-xform.evaluation:stored-runs
                          store "walks" :variants '("transformed" "original") :seeds '(1)))))
        (is (equal '(("extra" 1) ("original" 1) ("original" 2) ("transformed" 1) ("transformed" 2))
                   (keys (cram-xform.evaluation:stored-runs store "walks"))))
        (is (equal '(("transformed" 1) ("transformed" 2) ("original" 1) ("original" 2))
                   (keys (cram-xform.evaluation:stored-runs
                          store "walks" :variants '("transformed" "original")))))))))

(test the-store-is-in-wal-mode
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((path (merge-pathnames "runs.sqlite" directory)))
      (cram-xform.evaluation:with-run-store (store path)
        (cram-xform.evaluation:record-run store (stored-run "original" 1)))
      (sqlite:with-open-database (database (namestring path))
        (is (string-equal "wal" (sqlite:execute-single database "PRAGMA journal_mode")))))))

(test merging-stores-adds-each-run-once
  (cram-xform.tests:with-temporary-directory (directory)
    (flet ((path (name) (merge-pathnames name directory)))
      (cram-xform.evaluation:with-run-store (store (path "a.sqlite"))
        (cram-xform.evaluation:record-run store (stored-run "original" 1 :actions 1))
        (cram-xform.evaluation:record-run store (stored-run "original" 3 :actions 3)))
      (cram-xform.evaluation:with-run-store (store (path "b.sqlite"))
        (cram-xform.evaluation:record-run store (stored-run "original" 2 :actions 2))
        (cram-xform.evaluation:record-run store (stored-run "original" 3 :actions 30)))
      (cram-xform.evaluation:with-run-store (store (path "merged.sqlite"))
        (is (= 3 (cram-xform.evaluation:merge-run-stores store (list (path "a.sqlite")
                                                                     (path "b.sqlite")))))
        (is (= 0 (cram-xform.evaluation:merge-run-stores store (list (path "b.sqlite")))))
        (is (equal '((1 (:actions 1)) (2 (:actions 2)) (3 (:actions 3)))
                   (mapcar (lambda (run) (list (cram-xform.evaluation:run-seed run)
                                               (cram-xform.evaluation:run-metrics run)))
                           (cram-xform.evaluation:stored-runs store "walks"))))
        (signals error (cram-xform.evaluation:merge-run-stores store (list (path "none.sqlite"))))))))
