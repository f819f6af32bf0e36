;;;; The directory an evaluation writes into, made absolute once.

(in-package #:cram-xform.evaluation)

(defun output-directory (out)
  "OUT (a pathname or namestring, such as make's OUT=results) as an absolute
directory pathname, a relative one taken from the current directory: the
reports name their files relative to it, and the workers, started elsewhere,
write into it."
  (uiop:ensure-absolute-pathname (uiop:ensure-directory-pathname out) (uiop:getcwd)))
