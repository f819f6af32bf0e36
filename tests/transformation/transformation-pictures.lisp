;;;; Tests of src/transformation/transformation-pictures.lisp: DOT and SVG pictures of a plan's tree before and after applying rules.

(in-package #:cram-xform.transformation.tests)

(def-suite transformation-pictures :in transformation
  :description "Pictures of task trees before and after transformation.")

(in-suite transformation-pictures)

(defun file-text (pathname)
  "The contents of the file PATHNAME."
  (uiop:read-file-string pathname))

(test pictures-show-the-tree-before-and-after-the-rules-and-after-the-next-run
  (with-fixture-plan (fixture-notes '(:a :b))
    (register-swap-notes-rule)
    (register-shout-notes-rule)
    (let ((rules (plt:transformation-rules)))
    (cram-xform.tests:with-temporary-directory (directory)
      (let ((ran nil))
        (multiple-value-bind (applications pathnames)
            (plt:save-transformation-pictures 'fixture-notes directory
                                              :prefix "notes" :rules '(swap-notes-rule)
                                              :run-transformed (lambda ()
                                                                 (setf ran t)
                                                                 (performed 'fixture-notes '(:a :b))))
          (is-true ran)
          (is (equal '(swap-notes-rule) (mapcar #'plt:rule-application-rule applications))
              "only the rules asked for")
          (is (equal '("notes-before.dot" "notes-before.svg" "notes-transformed.dot" "notes-transformed.svg"
                       "notes-after-run.dot" "notes-after-run.svg")
                     (mapcar #'file-namestring pathnames)))
          (is-true (every #'probe-file pathnames))
          (let ((before (file-text (first pathnames)))
                (transformed (file-text (third pathnames))))
            (is (search "digraph" before))
            (is (null (search "dashed" before)))
            (is (search "dashed" transformed) "the moved note is drawn dashed"))
          (is (search "<svg" (file-text (second pathnames)))))))
    (is (equal rules (plt:transformation-rules)) "the registry is as it was"))))

(test pictures-are-cut-at-a-depth-below-the-plan-or-show-the-whole-tree
  (with-fixture-plan (fixture-transports *four-transports*)
    (cram-xform.tests:with-temporary-directory (directory)
      (let ((cut (first (nth-value 1 (plt:save-transformation-pictures 'fixture-transports directory
                                                                       :prefix "cut" :depth 1))))
            (whole (first (nth-value 1 (plt:save-transformation-pictures 'fixture-transports directory
                                                                         :prefix "whole" :depth nil)))))
        (is (search "2 nodes below" (file-text cut)) "a transport holds a fetch and a delivery")
        (is (null (search "fetching" (file-text cut))))
        (is (search "fetching" (file-text whole)))
        (is (null (search "nodes below" (file-text whole))))))))

(test pictures-of-a-plan-that-has-not-run-are-refused
  (cpl:with-fresh-task-trees ()
    (cram-xform.tests:with-temporary-directory (directory)
      (signals plt:no-recorded-task-tree (plt:save-transformation-pictures 'fixture-notes directory)))))
