;;;; Numbers as text: exact for the data files, rounded for the tables people read.

(in-package #:cram-xform.evaluation)

(defun exact-number-text (number)
  "NUMBER as text that reads back as the same number in CSV, JSON and R: an
integer as it is, any other real as the shortest decimal that gives the same
double float (1.5, 8.167877823488541e-184)."
  (etypecase number
    (integer (princ-to-string number))
    (real (let ((*read-default-float-format* 'double-float))
            (prin1-to-string (float number 1d0))))))

(defun rounded-number-text (number &optional (digits 2))
  "NUMBER rounded to DIGITS decimals, or `-' when it is NIL."
  (if number (format nil "~,vf" digits number) "-"))

(defun percent-change-text (percent)
  "The percent change PERCENT as `+6.92%' or `-30.72%', or `-' when it is NIL."
  (if percent (format nil "~:[~;+~]~,2f%" (>= percent 0) percent) "-"))

(defun p-value-text (p-value)
  "The p-value P-VALUE as the thesis writes it: `< 0.001' below a thousandth,
else three decimals; `-' when it is NIL."
  (cond ((null p-value) "-")
        ((< p-value 0.001d0) "< 0.001")
        (t (format nil "~,3f" p-value))))
