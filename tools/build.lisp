;;;; make build: compiles the whole Lisp system, failing on any warning.

(load (merge-pathnames "setup.lisp" *load-truename*))
(cl-user::load-strictly "cram-xform")
(format t "~&cram-xform built.~%")
