;;;; make bench: builds, loads every file in bench/ and prints the figures.
;;;; With BENCH=<layer> in the environment, only that layer's benchmarks run.

(load (merge-pathnames "setup.lisp" *load-truename*))
(cl-user::load-strictly "cram-xform")

(let ((*compile-verbose* nil) (*compile-print* nil)
      (directory (merge-pathnames "bench/" cl-user::*cram-xform-root*))
      (fasl-directory (merge-pathnames "build/fasl/bench/" cl-user::*cram-xform-root*)))
  (ensure-directories-exist fasl-directory)
  (flet ((load-compiled (file)
           (load (compile-file file :output-file
                               (merge-pathnames (make-pathname :type "fasl")
                                                (merge-pathnames (file-namestring file)
                                                                 fasl-directory))))))
    (load-compiled (merge-pathnames "harness.lisp" directory))
    (dolist (file (sort (remove "harness" (directory (merge-pathnames "*.lisp" directory))
                                :key #'pathname-name :test #'string=)
                        #'string< :key #'pathname-name))
      (load-compiled file))))

(let ((layer (uiop:getenv "BENCH")))
  (uiop:symbol-call :cram-xform.bench :run-benchmarks
                    :layer (and layer (plusp (length layer)) layer)))
(uiop:quit 0)
