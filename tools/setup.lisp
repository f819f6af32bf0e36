;;;; Loaded first by every make target: finds the project and keeps its fasls in build/.

(require :asdf)

(defparameter cl-user::*cram-xform-root*
  (truename (merge-pathnames "../" (uiop:pathname-directory-pathname *load-truename*)))
  "The project's directory.")

(asdf:initialize-source-registry
 `(:source-registry (:directory ,cl-user::*cram-xform-root*) :inherit-configuration))

(asdf:initialize-output-translations
 `(:output-translations
   (,(merge-pathnames "**/*.*" cl-user::*cram-xform-root*)
    ,(merge-pathnames "build/fasl/**/*.*" cl-user::*cram-xform-root*))
   :inherit-configuration))

(defun cl-user::load-dependencies ()
  "Load the libraries cram-xform uses, so that the strict compilation of our
own systems sees only our own warnings."
  (let ((*compile-verbose* nil) (*compile-print* nil))
    (handler-bind ((warning #'muffle-warning))
      (asdf:load-systems "alexandria" "cffi" "trivial-garbage" "bordeaux-threads"
                         "lparallel" "cl-ppcre" "yason" "cl-csv" "sqlite" "fiveam"))))

(defun cl-user::load-strictly (&rest systems)
  "Load SYSTEMS so that any warning, style warnings included, is an error.
Redefinitions are not: loading a fasl redefines what compiling it defined."
  (cl-user::load-dependencies)
  (let ((*compile-verbose* nil) (*compile-print* nil))
    (handler-bind ((sb-kernel:redefinition-warning #'muffle-warning)
                   (warning (lambda (condition)
                              (format *error-output* "~&Build failed on a warning:~%~a~%"
                                      condition)
                              (uiop:quit 2))))
      (apply #'asdf:load-systems systems))))
