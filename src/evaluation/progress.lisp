;;;; The progress bar on stderr: runs done of the total, runs per second, and the time left.

(in-package #:cram-xform.evaluation)

(defstruct (progress (:constructor %make-progress (label total already-done stream))
                     (:copier nil))
  "The progress of a batch of runs, drawn on STREAM: TOTAL runs, of which
ALREADY-DONE were stored before this batch began."
  (label "" :type string :read-only t)
  (total 0 :type (integer 0) :read-only t)
  (already-done 0 :type (integer 0) :read-only t)
  (done 0 :type (integer 0))
  (stream nil :read-only t)
  (start-time (get-internal-real-time) :read-only t)
  (last-drawn nil))

(defparameter *progress-bar-width* 30
  "How many characters the bar itself is wide.")

(defparameter *progress-redraw-seconds* 0.25d0
  "The shortest time between two drawings of the bar, so a fast batch does not
flood the terminal.")

(defun seconds-since (internal-time)
  "The wall-clock seconds since INTERNAL-TIME, a `get-internal-real-time' value."
  (/ (- (get-internal-real-time) internal-time) (float internal-time-units-per-second 1d0)))

(defun format-duration (seconds)
  "SECONDS as h:mm:ss or m:ss."
  (multiple-value-bind (minutes seconds) (floor (round seconds) 60)
    (multiple-value-bind (hours minutes) (floor minutes 60)
      (if (plusp hours)
          (format nil "~d:~2,'0d:~2,'0d" hours minutes seconds)
          (format nil "~d:~2,'0d" minutes seconds)))))

(defun progress-line (progress)
  "The text of PROGRESS's bar as it stands."
  (let* ((total (progress-total progress))
         (done (+ (progress-already-done progress) (progress-done progress)))
         (elapsed (seconds-since (progress-start-time progress)))
         (rate (if (plusp elapsed) (/ (progress-done progress) elapsed) 0d0))
         (filled (if (plusp total) (floor (* *progress-bar-width* done) total)
                     *progress-bar-width*)))
    (format nil "~a [~v,,,'#a~v,,,'.a] ~d/~d runs  ~,2f runs/s  ~a"
            (progress-label progress) filled "" (- *progress-bar-width* filled) ""
            done total rate
            (cond ((= done total) (format nil "done in ~a" (format-duration elapsed)))
                  ((plusp rate) (format nil "~a left" (format-duration (/ (- total done) rate))))
                  (t "time left unknown")))))

(defun draw-progress (progress &key force)
  "Draw PROGRESS over its previous line, unless it was drawn a moment ago and
FORCE is false."
  (alexandria:when-let ((stream (progress-stream progress)))
    (when (or force (null (progress-last-drawn progress))
              (>= (seconds-since (progress-last-drawn progress)) *progress-redraw-seconds*))
      (setf (progress-last-drawn progress) (get-internal-real-time))
      (format stream "~c~a~c[K" #\Return (progress-line progress) (code-char 27))
      (finish-output stream))))

(defun make-progress (label total already-done stream)
  "A progress bar labelled LABEL for TOTAL runs, ALREADY-DONE of them stored
before, drawn on STREAM (NIL draws nothing); drawn once at the start."
  (let ((progress (%make-progress label total already-done stream)))
    (draw-progress progress :force t)
    progress))

(defun advance-progress (progress)
  "Count one more finished run in PROGRESS and redraw it."
  (incf (progress-done progress))
  (draw-progress progress
                 :force (= (progress-total progress)
                           (+ (progress-already-done progress) (progress-done progress)))))

(defun finish-progress (progress)
  "Draw PROGRESS a last time and end its line."
  (alexandria:when-let ((stream (progress-stream progress)))
    (draw-progress progress :force t)
    (terpri stream)
    (finish-output stream)))
