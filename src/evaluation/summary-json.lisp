;;;; summary.json: the experiments' summaries as JSON, for programs.

(in-package #:cram-xform.evaluation)

(defun write-json-string (string stream)
  "Write STRING to STREAM as a JSON string."
  (write-char #\" stream)
  (loop for character across string
        for code = (char-code character)
        do (case character
             (#\" (write-string "\\\"" stream))
             (#\\ (write-string "\\\\" stream))
             (#\Newline (write-string "\\n" stream))
             (#\Return (write-string "\\r" stream))
             (#\Tab (write-string "\\t" stream))
             (t (if (< code 32)
                    (format stream "\\u~4,'0x" code)
                    (write-char character stream)))))
  (write-char #\" stream))

(defun write-json (value stream &optional (indent 0))
  "Write VALUE to STREAM as JSON: NIL is null, :true and :false booleans, a
real a number (`exact-number-text'), a string a string, a vector an array, and
a list of (string . value) conses an object."
  (flet ((newline (depth)
           (format stream "~%~v@{ ~}" (* 2 depth) nil)))
    (cond ((null value) (write-string "null" stream))
          ((eq value :true) (write-string "true" stream))
          ((eq value :false) (write-string "false" stream))
          ((realp value) (write-string (exact-number-text value) stream))
          ((stringp value) (write-json-string value stream))
          ((vectorp value)
           (write-char #\[ stream)
           (loop for element across value
                 for first = t then nil
                 do (unless first (write-char #\, stream))
                    (newline (1+ indent))
                    (write-json element stream (1+ indent)))
           (when (plusp (length value)) (newline indent))
           (write-char #\] stream))
          ((and (consp value) (every (lambda (entry) (and (consp entry) (stringp (car entry))))
                                     value))
           (write-char #\{ stream)
           (loop for (key . element) in value
                 for first = t then nil
                 do (unless first (write-char #\, stream))
                    (newline (1+ indent))
                    (write-json-string key stream)
                    (write-string ": " stream)
                    (write-json element stream (1+ indent)))
           (newline indent)
           (write-char #\} stream))
          (t (error "write-json: ~s is no JSON value." value)))))

(defun variant-summary-json (summary)
  "The JSON object of the `variant-summary' SUMMARY."
  `(("variant" . ,(variant-summary-variant summary))
    ("runs" . ,(variant-summary-runs summary))
    ("used" . ,(- (variant-summary-runs summary) (variant-summary-errors summary)))
    ("errors" . ,(variant-summary-errors summary))
    ("failed" . ,(variant-summary-failed summary))
    ("crashed" . ,(variant-summary-crashed summary))
    ("error_pct" . ,(variant-summary-error-percent summary))
    ("wall_s_mean" . ,(variant-summary-wall-seconds summary))
    ("metrics" . ,(loop for (key . statistics) in (variant-summary-metrics summary)
                        collect (cons (metric-column key)
                                      `(("count" . ,(getf statistics :count))
                                        ("mean" . ,(getf statistics :mean))
                                        ("variance" . ,(getf statistics :variance))
                                        ("sd" . ,(getf statistics :standard-deviation))))))
    ("vs_baseline"
     . ,(when (variant-summary-comparisons summary)
          (cons (cons "error_pct_change" (variant-summary-error-percent-change summary))
                (loop for (key . comparison) in (variant-summary-comparisons summary)
                      collect (cons (metric-column key)
                                    `(("percent_change" . ,(getf comparison :percent-change))
                                      ("t" . ,(getf comparison :t-statistic))
                                      ("df" . ,(getf comparison :degrees-of-freedom))
                                      ("p_lower" . ,(getf comparison :p-value))))))))
    ("failures" . ,(coerce (loop for (message . count) in (variant-summary-failures summary)
                                 collect `(("message" . ,message) ("count" . ,count)))
                           'vector))))

(defun experiment-summary-json (summary)
  "The JSON object of the `experiment-summary' SUMMARY."
  `(("experiment" . ,(experiment-summary-name summary))
    ("description" . ,(experiment-summary-description summary))
    ("baseline" . ,(experiment-summary-baseline summary))
    ("shard" . ,(experiment-summary-shard summary))
    ("variants" . ,(coerce (mapcar #'variant-summary-json (experiment-summary-variants summary))
                           'vector))))

(defun write-summary-json (summaries path)
  "Write SUMMARIES, a list of `experiment-summary's, to PATH as the JSON object
{\"experiments\": [...]}.  Returns PATH."
  (with-open-file (stream path :direction :output :if-exists :supersede
                               :external-format :utf-8)
    (write-json `(("experiments" . ,(coerce (mapcar #'experiment-summary-json summaries)
                                            'vector)))
                stream)
    (terpri stream))
  path)
