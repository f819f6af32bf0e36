;;;; Benchmarks of the reasoning layer: task-tree queries on synthetic pick-and-place trees of 10^3 to 10^6 nodes, beside SWI-Prolog.

(defpackage #:cram-xform.reasoning.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.reasoning.bench)

;;; Synthetic trees shaped like pick-and-place traces, recorded by running a
;;; top-level plan: each transport fetches (navigating, looking, detecting,
;;; picking up with four moving-tcp motions and gripping) and delivers
;;; (navigating, placing with four moving-tcp motions and releasing), 19
;;; nodes in all, every one a perform goal node with its own designator.
;;; Transports take their objects from 20 locations in turn, as the figures
;;; the issue quotes for SWI-Prolog assume.  The actions run no robot: they
;;; perform their subtasks and return.

(defparameter *location-count* 20
  "How many distinct locations the transports fetch from.")

(defparameter *nodes-per-transport* 19
  "The nodes of one transport's subtree.")

(defparameter *object-types* '(:breakfast-cereal :milk :cup :bowl :spoon)
  "The types of the objects transported, in turn.")

(defvar *locations* #()
  "The location designators transports fetch from.")

(defun perform-synthetic (designator function)
  "Record DESIGNATOR as a perform goal node of the running task and run
FUNCTION, of the designator, as its code."
  (cpl:call-as-task exe:*perform-form* '(exe:perform ?designator) function (list designator)))

(defun nothing-to-do (designator)
  "The code of a synthetic leaf action: nothing."
  designator)

(defun perform-action (type)
  "A leaf action of TYPE."
  (let ((?type type))
    (perform-synthetic (desig:an action (type ?type)) #'nothing-to-do)))

(defun perform-motion (type)
  "A motion of TYPE."
  (let ((?type type))
    (perform-synthetic (desig:a motion (type ?type)) #'nothing-to-do)))

(defun perform-hand-action (type object final-motion)
  "The action TYPE (picking-up or placing) on OBJECT: four moving-tcp
motions, then FINAL-MOTION."
  (let ((?type type) (?object object))
    (perform-synthetic (desig:an action (type ?type) (object ?object))
                       (lambda (designator)
                         (dotimes (index 4)
                           (perform-motion :moving-tcp))
                         (perform-motion final-motion)
                         designator))))

(defun perform-transport (index)
  "The INDEX-th synthetic transport."
  (let* ((?object (let ((?type (nth (mod index (length *object-types*)) *object-types*)))
                    (desig:an object (type ?type))))
         (?location (aref *locations* (mod index *location-count*)))
         (?pose (cl-tf:make-pose-stamped "map" 0.0
                                         (cl-tf:make-3d-vector (mod index 7) (mod index 11) 0.8)
                                         (cl-tf:make-identity-rotation)))
         (?target (desig:a location (pose ?pose))))
    (perform-synthetic
     (desig:an action (type transporting) (object ?object) (location ?location) (target ?target))
     (lambda (designator)
       (perform-synthetic (desig:an action (type fetching) (object ?object) (location ?location))
                          (lambda (fetching)
                            (perform-action :navigating)
                            (perform-action :looking)
                            (perform-action :detecting)
                            (perform-hand-action :picking-up ?object :gripping)
                            fetching))
       (perform-synthetic (desig:an action (type delivering) (object ?object) (target ?target))
                          (lambda (delivering)
                            (perform-action :navigating)
                            (perform-hand-action :placing ?object :releasing)
                            delivering))
       designator))))

(cpl:def-top-level-cram-function synthetic-pick-and-place (transport-count)
  (dotimes (index transport-count)
    (perform-transport index)))

(defun build-synthetic-tree (node-count)
  "Record the synthetic plan with about NODE-COUNT nodes; its tree."
  (cpl:remove-top-level-task-tree 'synthetic-pick-and-place)
  (setf *locations* (coerce (loop for index below *location-count*
                                  collect (let ((?name (format nil "location-~d" index)))
                                            (desig:a location (on "CounterTop") (name ?name))))
                            'vector))
  (synthetic-pick-and-place (max 1 (round (- node-count 2) *nodes-per-transport*)))
  (cpl:get-top-level-task-tree 'synthetic-pick-and-place))

;;; Timing.  The harness's seconds-of reads get-internal-real-time, whose
;;; clock here ticks in milliseconds, while a first solution takes
;;; microseconds; and the machine's two cores are shared, so that wall-clock
;;; times of longer queries vary by a factor of two from run to run.  Our
;;; figures are therefore the processor time the query took (getrusage, to
;;; the microsecond), and so are SWI-Prolog's (statistics(cputime)).  Even
;;; that varies up to twofold between runs of one query in one process: the
;;; kernel's memory monitor (kdamond) pages out heap pages it finds idle and
;;; clears the page tables' access bits, so a run may fault pages back in or
;;; walk the page tables more.  The pair queries therefore run five times;
;;; their figure is the fewest seconds, with the first run and the median
;;; beside it.

(defun cpu-seconds ()
  "The processor time this process has used, in seconds."
  (/ (get-internal-run-time) (float internal-time-units-per-second 1d0)))

(defun precise-seconds-of (thunk)
  "The processor seconds one call of THUNK takes."
  (let ((start (cpu-seconds)))
    (funcall thunk)
    (- (cpu-seconds) start)))

;;; The queries.

(defparameter *top-level-path* '((cpl:top-level synthetic-pick-and-place))
  "The path of the synthetic plan's top-level node.")

(prolog:def-fact-group reasoning-bench-rules ()
  ;; The pairs of transports from the same location: the core of the
  ;; both-hands applicability predicate, the query SWI-Prolog runs too.
  (prolog:<- (bench-same-location-transports ?top-level ?path ?first ?second)
    (task-transporting-action ?top-level ?path ?first ?_)
    (task-location-description-equal ?first ?second)
    (task-transporting-action ?top-level ?path ?second ?_)
    (not (== ?first ?second)))

  ;; The same pairs with the goals in the thesis' order (section 3.1.4): both
  ;; transports enumerated, then their locations compared, every pair.
  (prolog:<- (bench-same-location-transports-thesis-order ?top-level ?path ?first ?second)
    (task-transporting-action ?top-level ?path ?second ?_)
    (task-transporting-action ?top-level ?path ?first ?_)
    (not (== ?first ?second))
    (task-location-description-equal ?first ?second))

  ;; The thesis' both-hands applicability predicate (section 3.1.4), with the
  ;; top-level name and path as arguments instead of the transformation
  ;; framework's top-level-name and top-level-path, its goals ordered so that
  ;; the first transport's paths and actions are found once per transport and
  ;; the second comes from the index of equal locations.
  (prolog:<- (bench-transporting-siblings ?top-level ?path
                                          (?first-path ?first-fetching-desig)
                                          (?second-path ?first-delivering-desig))
    (task-transporting-action ?top-level ?path ?first ?_)
    (without-replacement ?first)
    (task-full-path ?first ?first-path)
    (task-fetching-action ?top-level ?first-path ?_ ?first-fetching-desig)
    (task-delivering-action ?top-level ?first-path ?_ ?first-delivering-desig)
    (task-location-description-equal ?first ?second)
    (task-transporting-action ?top-level ?path ?second ?_)
    (not (== ?first ?second))
    (without-replacement ?second)
    (task-full-path ?second ?second-path)))

(defun query-bindings ()
  "The bindings every benchmark query starts from."
  `((?path . ,*top-level-path*)))

(defun first-transport-seconds ()
  "The seconds to the first solution of task-specific-action :transporting."
  (precise-seconds-of (lambda ()
                (car (prolog:prolog '(task-specific-action synthetic-pick-and-place ?path
                                      :transporting ?task ?designator)
                                    (query-bindings))))))

(defun median (numbers)
  "The median of NUMBERS."
  (let ((sorted (sort (copy-list numbers) #'<)))
    (nth (floor (length sorted) 2) sorted)))

(defvar *peak-heap* 0
  "The most heap in use seen while counting solutions, in bytes.")

(defun note-heap ()
  "Remember the heap in use when it is the most so far."
  (setf *peak-heap* (max *peak-heap* (sb-kernel:dynamic-usage))))

(defun count-solutions (query)
  "The number of solutions of QUERY, visited one at a time without keeping
them, and the seconds it took."
  (let* ((count 0)
         (seconds (precise-seconds-of
                   (lambda ()
                     (prolog:do-solutions (solution query (query-bindings))
                       (declare (ignore solution))
                       (when (zerop (mod (incf count) 4096))
                         (note-heap)))))))
    (values count seconds)))

(defun best-count-solutions (query &key (runs 5))
  "The number of solutions of QUERY, and the fewest, the first and the median
processor seconds of RUNS runs."
  (let ((count 0) (times '()))
    (dotimes (run runs)
      (multiple-value-bind (run-count seconds) (count-solutions query)
        (setf count run-count)
        (push seconds times)))
    (setf times (nreverse times))
    (values count (reduce #'min times) (first times) (median times))))

(defun count-lazy-solutions (query)
  "The number of solutions of QUERY, walking the lazy list of PROLOG, and the
seconds it took.  What the caller keeps of the list's head keeps the
solutions seen so far, as any lazy list does."
  (let* ((count 0)
         (seconds (precise-seconds-of
                   (lambda ()
                     (cut:lazy-dolist (solution (prolog:prolog query (query-bindings)))
                       (declare (ignore solution))
                       (when (zerop (mod (incf count) 4096))
                         (note-heap)))))))
    (values count seconds)))

;;; SWI-Prolog, on the same tree exported as facts task(Id, Parent, Type, Location).

(defun export-tree-facts (tree pathname)
  "Write the perform nodes of TREE to PATHNAME as SWI-Prolog facts
task(Id, ParentId, Type, Location), Location being the location's name or none."
  (let ((ids (make-hash-table :test 'eq))
        (next-id 0))
    (with-open-file (out pathname :direction :output :if-exists :supersede)
      (cpl:map-task-tree
       (lambda (node)
         (setf (gethash node ids) (incf next-id))
         (let ((type (cram-xform.reasoning:task-action-type node)))
           (when type
             (let ((location (cram-xform.reasoning:task-location-description node)))
               (format out "task(~d,~d,'~(~a~)',~:[none~;'~:*~a'~]).~%"
                       next-id (gethash (cpl:task-tree-node-parent node) ids 0) type
                       (second (assoc :name location)))))))
       tree))
    pathname))

(defparameter *swi-program*
  ":- initialization(main, main).
:- dynamic task/4.
first_transport(T) :- task(T, _, transporting, _), !.
same_location_pair(A, B) :-
    task(A, _, transporting, L), L \\== none, task(B, _, transporting, L), A \\== B.
timed(Goal, Seconds) :-
    statistics(cputime, T0), call(Goal), statistics(cputime, T1), Seconds is T1 - T0.
peak_rss_mb(MB) :-
    read_file_to_string('/proc/self/status', Status, []),
    split_string(Status, \"\\n\", \"\", Lines),
    member(Line, Lines), string_concat(\"VmHWM:\", Rest, Line), !,
    split_string(Rest, \" \\t\", \" \\t\", Parts), exclude(==(\"\"), Parts, [KB|_]),
    number_string(K, KB), MB is K / 1024.
main :-
    current_prolog_flag(argv, [Facts, Pairs|_]),
    load_files(Facts, []),
    timed(first_transport(_), Cold), format(\"first-cold ~6f~n\", [Cold]),
    timed(first_transport(_), Warm), format(\"first-warm ~6f~n\", [Warm]),
    timed(aggregate_all(count, task(_, _, transporting, _), N), All),
    format(\"all-transports ~d ~6f~n\", [N, All]),
    (   Pairs == yes
    ->  findall(S, (between(1, 3, _),
                    timed(aggregate_all(count, same_location_pair(_, _), P), S)),
                [First|Rest]),
        min_list([First|Rest], Best),
        aggregate_all(count, same_location_pair(_, _), P),
        format(\"pairs ~d ~6f ~6f~n\", [P, Best, First])
    ;   true ),
    peak_rss_mb(MB), format(\"peak-rss ~2f~n\", [MB]).
"
  "The SWI-Prolog program timing the same queries on the exported facts.")

(defun run-swi-prolog (tree pairs)
  "Time the queries in SWI-Prolog on TREE exported as facts, the pairs too
when PAIRS; an alist (label . numbers), or NIL when swipl is missing."
  (let ((directory (merge-pathnames "build/bench/" cl-user::*cram-xform-root*)))
    (ensure-directories-exist directory)
    ;; Not a .pl file: swipl would load a second .pl argument as a program.
    (let ((facts (merge-pathnames "reasoning-tree.facts" directory))
          (program (merge-pathnames "reasoning-queries.pl" directory)))
      (export-tree-facts tree facts)
      (with-open-file (out program :direction :output :if-exists :supersede)
        (write-string *swi-program* out))
      (unwind-protect
           (run-swi-prolog-program program (list (namestring facts) (if pairs "yes" "no")))
        (delete-file facts)))))

(defun swi-figure (swi label index)
  "The INDEX-th number SWI-Prolog reported under LABEL, or NIL."
  (nth index (cdr (assoc label swi :test #'string=))))

(defun figure-beside-swi (label ours swi-value unit &optional goal)
  "Print our figure OURS and SWI-Prolog's SWI-VALUE with their ratio."
  (figure label ours unit goal)
  (when swi-value
    (figure (format nil "  SWI-Prolog 9 (ours/SWI: ~,2f)" (if (zerop swi-value) 0 (/ ours swi-value)))
            swi-value unit)))

;;; The benchmark.

(defun bench-tree-size (node-count &key pairs peak)
  "Build a synthetic tree of about NODE-COUNT nodes, time the queries on it,
and the same in SWI-Prolog; with PAIRS the pair queries as well, with PEAK the
peak heap while enumerating all solutions."
  (sb-ext:gc :full t)
  (let* ((build-seconds 0d0)
         (tree (let (tree)
                 (setf build-seconds (precise-seconds-of
                                      (lambda () (setf tree (build-synthetic-tree node-count)))))
                 tree))
         (nodes (cpl:task-tree-size tree))
         (transports (length (cram-xform.reasoning:tasks-of-type tree :transporting))))
    (sb-ext:gc :full t)
    (format t "~&~% -- ~:d nodes, ~:d transports --~%" nodes transports)
    (figure "recording the tree (running the plan, CPU)" build-seconds "s")
    (figure "heap in use with the tree and its index" (heap-used-mb) "MB")
    (let ((cold (first-transport-seconds))
          (warm (median (loop repeat 21 collect (first-transport-seconds))))
          (swi (run-swi-prolog tree pairs)))
      (figure-beside-swi "first transporting action, first query (ms)" (* 1000 cold)
                         (let ((value (swi-figure swi "first-cold" 0))) (and value (* 1000 value)))
                         "ms" "< 10 ms at 10^6")
      (figure-beside-swi "first transporting action, later queries (ms)" (* 1000 warm)
                         (let ((value (swi-figure swi "first-warm" 0))) (and value (* 1000 value)))
                         "ms")
      (setf *peak-heap* (sb-kernel:dynamic-usage))
      (multiple-value-bind (count seconds)
          (count-solutions '(task-specific-action synthetic-pick-and-place ?path :transporting ?task ?designator))
        (figure-beside-swi (format nil "all ~:d transporting actions (s)" count) seconds
                           (swi-figure swi "all-transports" 1) "s"))
      (when pairs
        (multiple-value-bind (count best first median)
            (best-count-solutions '(bench-same-location-transports synthetic-pick-and-place ?path ?a ?b))
          (figure-beside-swi (format nil "all ~:d same-location transport pairs, best of 5 (s)" count)
                             best (swi-figure swi "pairs" 1) "s")
          (figure "  our first run and median, SWI-Prolog's first run (s)"
                  (format nil "~,3f, ~,3f, ~@[~,3f~]" first median (swi-figure swi "pairs" 2)) ""))
        (when (<= transports 1000)
          (multiple-value-bind (count seconds)
              (count-solutions '(bench-same-location-transports-thesis-order
                                 synthetic-pick-and-place ?path ?a ?b))
            (figure (format nil "  the same ~:d, goals in the thesis' order (s)" count) seconds "s")))
        (figure "  the same, walking the lazy list of prolog (s)"
                (nth-value 1 (count-lazy-solutions
                              '(bench-same-location-transports synthetic-pick-and-place ?path ?a ?b)))
                "s")
        (multiple-value-bind (count best first median)
            (best-count-solutions '(bench-transporting-siblings synthetic-pick-and-place ?path ?first ?second))
          (figure (format nil "thesis' both-hands predicate, all ~:d solutions, best of 5 (s)" count)
                  best "s" "< 1 s at 10^5")
          (figure "  its first run and median (s)" (format nil "~,3f, ~,3f" first median) "")))
      ;; A later run of the plan in its tree, as a transformed plan runs
      ;; again: the index is kept current by the run or rebuilt by the first
      ;; query after it.
      (let ((transport-count (max 1 (round (- node-count 2) *nodes-per-transport*))))
        (sb-ext:gc :full t)
        (figure "a later run of the plan in its tree (CPU)"
                (precise-seconds-of (lambda () (synthetic-pick-and-place transport-count))) "s")
        (figure "first transporting action, first query after it (ms)" (* 1000 (first-transport-seconds)) "ms"))
      (when peak
        (multiple-value-bind (count seconds)
            (count-solutions '(task synthetic-pick-and-place nil ?node))
          (figure (format nil "all ~:d nodes through task/3 (s)" count) seconds "s"))
        (figure "peak heap while enumerating all solutions" (/ *peak-heap* 1048576d0) "MB" "< 1,024 MB")
        (figure "  SWI-Prolog 9 peak resident memory" (swi-figure swi "peak-rss" 0) "MB")))
    (cpl:remove-top-level-task-tree 'synthetic-pick-and-place)
    (setf *locations* #())))

(define-benchmark task-tree-queries (:layer :reasoning)
  (bench-tree-size 1000 :pairs t)
  (bench-tree-size 10000 :pairs t)
  (bench-tree-size 100000 :pairs t)
  (bench-tree-size 1000000 :peak t))
