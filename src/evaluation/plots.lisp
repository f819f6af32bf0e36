;;;; Box plots per variant through gnuplot, like the thesis' Figures 4.1 to 4.6.

(in-package #:cram-xform.evaluation)

(defparameter *plotted-metrics* '(:navigation-distance :gripper-distance :actions)
  "The metrics that get a box plot, as in the thesis' figures.")

(define-condition plot-error (simple-error)
  ()
  (:documentation "Signalled when gnuplot is missing or fails to draw a plot;
the message holds gnuplot's own."))

(defvar *png-terminal* nil
  "The gnuplot terminal for PNGs, pngcairo when this gnuplot has it, else png;
found out on the first plot.")

(defun run-gnuplot (script)
  "Run gnuplot on SCRIPT, a string; a `plot-error' with its messages when it fails."
  (multiple-value-bind (output error-output status)
      (handler-case (uiop:run-program '("gnuplot") :input (make-string-input-stream script)
                                                   :output nil :error-output :string
                                                   :ignore-error-status t)
        (error (condition)
          (error 'plot-error :format-control "Could not run gnuplot: ~a"
                             :format-arguments (list (condition-message condition)))))
    (declare (ignore output))
    (unless (zerop status)
      (error 'plot-error :format-control "gnuplot failed (status ~d):~%~a"
                         :format-arguments (list status error-output)))
    error-output))

(defun png-terminal ()
  "The gnuplot terminal to draw PNGs with."
  (or *png-terminal*
      (setf *png-terminal*
            (if (search "pngcairo" (run-gnuplot "set terminal"))
                "pngcairo"
                "png"))))

(defun gnuplot-string (string)
  "STRING as a gnuplot string literal."
  (format nil "\"~a\"" (cl-ppcre:regex-replace-all "([\"\\\\])" string "\\\\\\1")))

(defun box-plot-script (title y-label groups path)
  "The gnuplot script that draws a box plot of GROUPS, a list of (label . values),
titled TITLE with the y axis Y-LABEL, into the PNG file PATH."
  (with-output-to-string (script)
    (format script "set terminal ~a size 520,440~%" (png-terminal))
    (format script "set output ~a~%" (gnuplot-string (uiop:native-namestring path)))
    (format script "set title ~a~%set ylabel ~a~%" (gnuplot-string title)
            (gnuplot-string y-label))
    (format script "set style fill solid 0.3 border -1~%set style data boxplot~%")
    (format script "set style boxplot outliers pointtype 7~%set pointsize 0.4~%")
    (format script "set boxwidth 0.5~%unset key~%set border 3~%set ytics nomirror~%")
    (format script "set xrange [0.4:~f]~%" (+ 0.6 (length groups)))
    (format script "set xtics nomirror scale 0 (~{~a~^, ~})~%"
            (loop for (label) in groups
                  for position from 1
                  collect (format nil "~a ~d" (gnuplot-string label) position)))
    (loop for (nil . values) in groups
          for index from 1
          do (format script "$group~d << EOD~%~{~a~%~}EOD~%" index
                     (mapcar #'exact-number-text values)))
    (format script "plot ~{~a~^, ~}~%"
            (loop for index from 1 to (length groups)
                  collect (format nil "$group~d using (~d):1" index index)))))

(defun write-box-plot (title y-label groups path)
  "Draw the box plot of GROUPS, (label . values) each, into the PNG file PATH;
groups without values are left out.  Returns PATH, or NIL when no group has values."
  (let ((groups (remove-if #'null groups :key #'cdr)))
    (when groups
      (ensure-directories-exist path)
      (when (probe-file path)
        (delete-file path))
      (let ((messages (run-gnuplot (box-plot-script title y-label groups path))))
        ;; gnuplot reports an output file it cannot write, and goes on.
        (unless (probe-file path)
          (error 'plot-error :format-control "gnuplot did not write ~a:~%~a"
                             :format-arguments (list path messages))))
      path)))

(defun write-box-plots (experiment runs directory)
  "Draw, for each of `*plotted-metrics*', a box plot per variant of EXPERIMENT
of the values in RUNS without error, into DIRECTORY/<column>.png.  Returns the
files written."
  (loop for key in *plotted-metrics*
        for unit = (metric-unit key)
        for path = (write-box-plot
                    (format nil "~a: ~a" (experiment-name experiment) (metric-label key))
                    (format nil "~a~:[ [~a]~;~*~]" (metric-label key) (string= unit "") unit)
                    (loop for variant in (experiment-variants experiment)
                          collect (cons variant
                                        (metric-values (remove variant runs :key #'run-variant
                                                                            :test #'string/=)
                                                       key)))
                    (merge-pathnames (make-pathname :name (metric-column key) :type "png")
                                     directory))
        when path
          collect path))
