;;;; Tests of scenarios/pictures.lisp: PNGs of the kitchen from above.

(in-package #:cram-xform.scenarios.tests)

(def-suite pictures :in scenarios :description "Kitchen pictures.")

(in-suite pictures)

(test a-kitchen-picture-is-a-png-of-the-asked-size
  (cram-xform.tests:with-temporary-directory (directory)
    (cram-xform.scenarios:with-scenario-world ((cram-xform.scenarios:find-scenario 1 :items 2))
      (let ((file (merge-pathnames "sub/kitchen.png" directory)))
        (is (equal file (cram-xform.scenarios:save-kitchen-picture file)))
        (is (equal (list cram-xform.scenarios:*picture-width* cram-xform.scenarios:*picture-height*)
                   (multiple-value-list (btr:png-size file))))))))
