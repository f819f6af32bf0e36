;;;; Benchmarks of the prolog layer: inferences per second (naive reverse) and solutions per second, beside SWI-Prolog.

(defpackage #:cram-xform.prolog.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.prolog.bench)

(prolog:def-fact-group prolog-bench-rules ()
  (prolog:<- (bench-append () ?list ?list))
  (prolog:<- (bench-append (?head . ?tail) ?list (?head . ?result))
    (bench-append ?tail ?list ?result))
  (prolog:<- (bench-reverse () ()))
  (prolog:<- (bench-reverse (?head . ?tail) ?reversed)
    (bench-reverse ?tail ?reversed-tail)
    (bench-append ?reversed-tail (?head) ?reversed))
  (prolog:<- (bench-copy () ()))
  (prolog:<- (bench-copy (?head . ?tail) (?head . ?copy))
    (bench-copy ?tail ?copy)))

(prolog:def-prolog-primitive bench-repeat (count)
  "COUNT solutions, binding nothing: a failure-driven loop's driver."
  (let ((left count))
    (lambda () (>= (decf left) 0))))

(defparameter *reverse-length* 30
  "The list naive reverse reverses: 496 logical inferences.")

(defparameter *reverse-runs* 20000
  "How many times the benchmark reverses it.")

(defparameter *solution-count* 1000000
  "How many solutions the enumeration benchmark asks for.")

(defun cpu-seconds-of (thunk)
  "The processor seconds one call of THUNK takes."
  (let ((start (get-internal-run-time)))
    (funcall thunk)
    (/ (- (get-internal-run-time) start) (float internal-time-units-per-second 1d0))))

(defun best-cpu-seconds-of (thunk &key (runs 3))
  "The fewest processor seconds of RUNS calls of THUNK."
  (loop repeat runs minimize (cpu-seconds-of thunk)))

(defparameter *swi-program*
  ":- initialization(main, main).
app([], L, L).
app([H|T], L, [H|R]) :- app(T, L, R).
nrev([], []).
nrev([H|T], R) :- nrev(T, RT), app(RT, [H], R).
timed(Goal, Seconds) :-
    statistics(cputime, T0), call(Goal), statistics(cputime, T1), Seconds is T1 - T0.
best(Goal, Best) :- findall(S, (between(1, 3, _), timed(Goal, S)), Ss), min_list(Ss, Best).
reverse_loop(N, L) :- ( between(1, N, _), nrev(L, _), fail ; true ).
main :-
    current_prolog_flag(argv, [LengthAtom, RunsAtom, CountAtom|_]),
    atom_number(LengthAtom, Length), atom_number(RunsAtom, Runs), atom_number(CountAtom, Count),
    numlist(1, Length, List),
    best(reverse_loop(Runs, List), Reverse), format(\"reverse ~6f~n\", [Reverse]),
    numlist(1, Count, Big),
    best(aggregate_all(count, member(_, Big), _), Members), format(\"member ~6f~n\", [Members]).
"
  "The same benchmarks in SWI-Prolog.")

(defun swi-seconds ()
  "SWI-Prolog's seconds for the reverse loop and the enumeration, an alist,
NIL when swipl is missing or fails."
  (let ((program (merge-pathnames "build/bench/prolog-bench.pl" cl-user::*cram-xform-root*)))
    (ensure-directories-exist program)
    (with-open-file (out program :direction :output :if-exists :supersede)
      (write-string *swi-program* out))
    (mapcar (lambda (entry) (cons (car entry) (second entry)))
            (run-swi-prolog-program program (mapcar #'princ-to-string
                                                    (list *reverse-length* *reverse-runs* *solution-count*))))))

(define-benchmark prolog-engine (:layer :prolog)
  (let* ((list (loop for index from 1 to *reverse-length* collect index))
         (inferences (* *reverse-runs* (/ (* (1+ *reverse-length*) (+ *reverse-length* 2)) 2)))
         (swi (swi-seconds))
         (reverse-seconds (best-cpu-seconds-of
                           (lambda ()
                             (prolog:prolog `(and (bench-repeat ,*reverse-runs*)
                                                  (bench-reverse ,list ?reversed)
                                                  (fail)))))))
    (figure "naive reverse of 30 elements, logical inferences/s (best of 3)"
            (round inferences reverse-seconds) "LIPS")
    (let ((swi-reverse (cdr (assoc "reverse" swi :test #'string=))))
      (when swi-reverse
        (figure (format nil "  SWI-Prolog 9 (ours/SWI: ~,2f)" (/ swi-reverse reverse-seconds))
                (round inferences swi-reverse) "LIPS")))
    (let* ((big (loop for index below *solution-count* collect index))
           (seconds (best-cpu-seconds-of
                     (lambda () (prolog:map-solutions #'identity `(member ?x ,big))))))
      (figure (format nil "~:d solutions of member/2, each a binding set (best of 3)" *solution-count*)
              (round *solution-count* seconds) "solutions/s")
      (let ((swi-member (cdr (assoc "member" swi :test #'string=))))
        (when swi-member
          (figure (format nil "  SWI-Prolog 9, counting them (ours/SWI: ~,2f)" (/ swi-member seconds))
                  (round *solution-count* swi-member) "solutions/s")))
      (figure "deterministic recursion over 10^6 elements: choicepoints, trail left"
              (let ((running (prolog::start-query `(bench-copy ,big ?copy) '())))
                (prolog::next-solution running)
                (let ((machine (prolog::query-machine running)))
                  (format nil "~d, ~d" (if (prolog::machine-choicepoints machine) 1 0)
                          (prolog::machine-trail-top machine))))
              ""))))
