;;;; Tests of src/utilities/lazy-lists.lisp: lazy lists compute only what is asked for.

(in-package #:cram-xform.utilities.tests)

(def-suite lazy-lists :in utilities
  :description "Lazy lists: construction, forcing and the lazy list functions.")

(in-suite lazy-lists)

(defun counting-naturals (counter)
  "The infinite lazy list 0, 1, 2, ...; COUNTER, a cons, counts in its car
how many elements have been computed."
  (cut:lazy-list ((i 0))
    (incf (car counter))
    (cut:cont i (1+ i))))

(test lazy-list-computes-its-first-element-at-once-and-the-rest-on-demand
  (let* ((counter (list 0))
         (naturals (counting-naturals counter)))
    (is (= 1 (car counter)))
    (is (= 0 (car naturals)))
    (is (= 0 (cut:lazy-car naturals)))
    (is (= 1 (cut:lazy-car (cut:lazy-cdr naturals))))
    (is (= 2 (car counter)))
    (is (= 5 (cut:lazy-elt naturals 5)))
    (is (= 6 (car counter)))
    (is (= 5 (cut:lazy-elt naturals 5)) "forced elements are kept, not recomputed")
    (is (= 6 (car counter)))))

(test lazy-list-generator-forms
  (is (equal '(0 1 2 3 4 5 6 7 8 9)
             (cut:force-ll (cut:lazy-list ((i 0)) (when (< i 10) (cut:cont i (1+ i)))))))
  (is (equal '(0 2 4)
             (cut:force-ll (cut:lazy-list ((i 0))
                             (cond ((> i 4) nil)
                                   ((oddp i) (cut:next (1+ i)))
                                   (t (cut:cont i (1+ i))))))))
  (is (equal '(1 2 :last)
             (cut:force-ll (cut:lazy-list ((i 1))
                             (if (< i 3) (cut:cont i (1+ i)) (cut:finish :last))))))
  (is (null (cut:lazy-list () (cut:finish)))))

(test the-generator-forms-are-errors-outside-a-lazy-list
  (signals error (eval '(cut:cont 1)))
  (signals error (eval '(cut:finish))))

(test force-ll-turns-a-lazy-list-into-an-ordinary-list
  (let ((list (cut:lazy-list ((i 0)) (when (< i 3) (cut:cont i (1+ i))))))
    (is (cut:lazy-tail-p (cdr list)))
    (is (eq list (cut:force-ll list)))
    (is (equal '(0 1 2) list))
    (is (= 3 (length list)))))

(test lazy-mapcar-maps-only-what-is-asked-for
  (let* ((counter (list 0))
         (squares (cut:lazy-mapcar (lambda (n) (* n n)) (counting-naturals counter))))
    (is (equal '(0 1 4 9) (cut:force-ll (cut:lazy-take 4 squares))))
    (is (= 4 (car counter)))
    (is (equal '(11 22) (cut:force-ll (cut:lazy-mapcar #'+ '(1 2 3) '(10 20)))))
    (is (null (cut:lazy-mapcar #'1+ nil)))))

(test lazy-mapcan-concatenates-lazily-and-skips-empty-results
  (let* ((counter (list 0))
         (pairs (cut:lazy-mapcan (lambda (n) (if (oddp n) (list n n) '()))
                                 (counting-naturals counter))))
    (is (equal '(1 1 3 3 5) (cut:force-ll (cut:lazy-take 5 pairs))))
    (is (= 6 (car counter))))
  (is (equal '((1 . a) (2 . b))
             (cut:force-ll (cut:lazy-mapcan (lambda (n s) (list (cons n s))) '(1 2) '(a b c)))))
  (signals error (cut:force-ll (cut:lazy-mapcan (lambda (n) n) '(1 2)))))

(test lazy-filter-keeps-matching-elements-and-can-stop
  (let ((counter (list 0)))
    (is (equal '(0 3 6) (cut:force-ll (cut:lazy-take 3 (cut:lazy-filter
                                                       (lambda (n) (zerop (mod n 3)))
                                                       (counting-naturals counter))))))
    (is (= 7 (car counter))))
  (is (equal '(0 1 2 3)
             (cut:force-ll (cut:lazy-filter (lambda (n) (values t (= n 3)))
                                            (counting-naturals (list 0)))))))

(test lazy-append-forces-each-list-only-when-reached
  (let* ((counter (list 0))
         (appended (cut:lazy-append '(a b) nil (counting-naturals counter))))
    (is (= 1 (car counter)) "the naturals computed their first element when made")
    (is (equal '(a b 0 1) (cut:force-ll (cut:lazy-take 4 appended))))
    (is (= 2 (car counter))))
  (is (null (cut:lazy-append)))
  (is (equal '(1 2) (cut:force-ll (cut:lazy-append nil '(1) nil '(2))))))

(test lazy-take-never-forces-beyond-what-it-takes
  (let ((counter (list 0)))
    (is (equal '(0 1 2) (cut:force-ll (cut:lazy-take 3 (counting-naturals counter)))))
    (is (= 3 (car counter))))
  (is (null (cut:lazy-take 0 '(1 2))))
  (is (equal '(1 2) (cut:force-ll (cut:lazy-take 5 '(1 2))))))

(test lazy-elt-skip-fold-and-dolist
  (is (null (cut:lazy-elt '(1 2) 5)))
  (is (= 3 (cut:lazy-car (cut:lazy-skip 3 (counting-naturals (list 0))))))
  (is (= 10 (cut:lazy-fold #'+ (cut:lazy-take 5 (counting-naturals (list 0))))))
  (is (= 110 (cut:lazy-fold #'+ '(1 2 3 4) :initial-value 100)))
  (let ((seen '()))
    (cut:lazy-dolist (n (cut:lazy-take 3 (counting-naturals (list 0))))
      (push n seen))
    (is (equal '(2 1 0) seen))))

(test lazy-cons-builds-a-lazy-list-by-hand
  (let* ((evaluated nil)
         (list (cut:lazy-cons 1 (progn (setf evaluated t) (list 2)))))
    (is (not evaluated))
    (is (equal '(1 2) (cut:force-ll list)))
    (is-true evaluated)))
