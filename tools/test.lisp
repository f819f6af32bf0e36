;;;; make test: builds strictly, runs every test, ends with `N passed, N failed'.
;;;; With LAYER=<layer> in the environment, only that layer's tests are loaded and run.

(load (merge-pathnames "setup.lisp" *load-truename*))

(let ((layer (uiop:getenv "LAYER")))
  (if (and layer (plusp (length layer)))
      (progn
        (cl-user::load-strictly (format nil "cram-xform/tests/~(~a~)" layer))
        (uiop:quit
         (if (uiop:symbol-call :cram-xform.tests :run-tests-and-report
                               :suite (uiop:find-symbol* (string-upcase layer)
                                                         (format nil "CRAM-XFORM.~:@(~a~).TESTS" layer)))
             0 1)))
      (progn
        (cl-user::load-strictly "cram-xform" "cram-xform/tests")
        (uiop:quit (if (uiop:symbol-call :cram-xform.tests :run-tests-and-report) 0 1)))))
