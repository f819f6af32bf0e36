;;;; The run store: every finished run in SQLite (OUT/runs.sqlite), so nothing is lost or counted twice.
;;;;
;;;; Two tables:
;;;;   runs    (experiment, variant, seed) primary key, status, failure,
;;;;           wall_seconds, worker, finished_at (universal time);
;;;;   metrics (experiment, variant, seed, name) primary key, value (a real,
;;;;           stored with its type: integers stay integers).
;;;; A run and its metrics go in with one transaction, in WAL mode with
;;;; synchronous=NORMAL: a process killed at any moment leaves either the whole
;;;; run or none of it, and the primary key keeps a run from being stored twice
;;;; (the first record of a key wins).  Resuming is asking which seeds are
;;;; stored; `merge-run-stores' combines the stores of shards.

(in-package #:cram-xform.evaluation)

(defstruct (run-store (:constructor %make-run-store (path connection))
                      (:copier nil))
  "An open run store: the SQLite database at PATH.  Safe to use from several
threads: every operation holds LOCK."
  (path nil :read-only t)
  (connection nil)
  (lock (bt:make-lock "run store") :read-only t))

;; The functions defstruct made, documented like every exported function.
(setf (documentation 'run-store-path 'function)
      "The file of the run store STORE.")

(defmethod print-object ((store run-store) stream)
  (print-unreadable-object (store stream :type t)
    (format stream "~a~:[ (closed)~;~]" (run-store-path store) (run-store-connection store))))

(defparameter *run-store-schema*
  '("CREATE TABLE IF NOT EXISTS runs (
       experiment TEXT NOT NULL, variant TEXT NOT NULL, seed INTEGER NOT NULL,
       status TEXT NOT NULL, failure TEXT, wall_seconds REAL NOT NULL,
       worker TEXT NOT NULL, finished_at INTEGER NOT NULL,
       PRIMARY KEY (experiment, variant, seed))"
    "CREATE TABLE IF NOT EXISTS metrics (
       experiment TEXT NOT NULL, variant TEXT NOT NULL, seed INTEGER NOT NULL,
       name TEXT NOT NULL, value,
       PRIMARY KEY (experiment, variant, seed, name))")
  "The statements that create the store's tables.  The metrics' value column
has no type, so that SQLite keeps integers and doubles as they are.")

(defparameter *busy-timeout-milliseconds* 60000
  "How long an operation waits for another process that holds the database's lock.")

(defun open-run-store (path)
  "Open the run store at PATH (a pathname designator), creating the file, its
directory and its tables when missing."
  (let ((path (uiop:ensure-pathname path :want-pathname t)))
    (ensure-directories-exist path)
    (let ((connection (sqlite:connect (uiop:native-namestring path)
                                      :busy-timeout *busy-timeout-milliseconds*)))
      (handler-bind ((error (lambda (condition)
                              (declare (ignore condition))
                              (sqlite:disconnect connection))))
        (sqlite:execute-single connection "PRAGMA journal_mode=WAL")
        (sqlite:execute-non-query connection "PRAGMA synchronous=NORMAL")
        (dolist (statement *run-store-schema*)
          (sqlite:execute-non-query connection statement)))
      (%make-run-store path connection))))

(defun close-run-store (store)
  "Close STORE; closing it again does nothing."
  (bt:with-lock-held ((run-store-lock store))
    (alexandria:when-let ((connection (run-store-connection store)))
      (setf (run-store-connection store) nil)
      (sqlite:disconnect connection))))

(defmacro with-run-store ((store path) &body body)
  "Run BODY with STORE bound to the run store at PATH, closed afterwards."
  `(let ((,store (open-run-store ,path)))
     (unwind-protect (progn ,@body)
       (close-run-store ,store))))

(defun store-connection (store)
  "The SQLite connection of STORE; an error when STORE is closed."
  (or (run-store-connection store)
      (error "The run store ~a is closed." (run-store-path store))))

(defmacro with-store-transaction ((connection store) &body body)
  "Run BODY holding STORE's lock with CONNECTION bound to its connection, in
one immediate transaction, committed when BODY returns and rolled back when it
does not."
  (alexandria:with-gensyms (committed)
    `(bt:with-lock-held ((run-store-lock ,store))
       (let ((,connection (store-connection ,store))
             (,committed nil))
         ;; IMMEDIATE takes the write lock at once, so a concurrent writer waits
         ;; here (busy timeout) rather than failing half-way.
         (sqlite:execute-non-query ,connection "BEGIN IMMEDIATE")
         (unwind-protect (multiple-value-prog1 (progn ,@body) (setf ,committed t))
           (sqlite:execute-non-query ,connection (if ,committed "COMMIT" "ROLLBACK")))))))

(defun metric-name (key)
  "The column name under which the metric KEY (a keyword) is stored."
  (string-downcase (symbol-name key)))

(defun metric-key (name)
  "The keyword of the metric stored as NAME."
  (alexandria:make-keyword (string-upcase name)))

(defun record-run (store run)
  "Store RUN in STORE, with its metrics, in one transaction.  True when it was
stored, NIL when STORE already had a run of that experiment, variant and seed
(which is kept)."
  (with-store-transaction (connection store)
    (let ((experiment (run-experiment-name run)) (variant (run-variant run)) (seed (run-seed run)))
      (unless (sqlite:execute-single
               connection "SELECT 1 FROM runs WHERE experiment = ? AND variant = ? AND seed = ?"
               experiment variant seed)
        (sqlite:execute-non-query
         connection "INSERT INTO runs (experiment, variant, seed, status, failure, wall_seconds,
                                       worker, finished_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"
         experiment variant seed (string-downcase (symbol-name (run-status run)))
         (run-failure run) (run-wall-seconds run) (run-worker run) (get-universal-time))
        (loop for (key value) on (run-metrics run) by #'cddr
              do (sqlite:execute-non-query
                  connection "INSERT INTO metrics (experiment, variant, seed, name, value)
                              VALUES (?, ?, ?, ?, ?)"
                  experiment variant seed (metric-name key) value))
        t))))

(defun completed-seeds (store experiment variant)
  "The seeds, in increasing order, of the runs of VARIANT of the experiment
named EXPERIMENT that STORE holds."
  (bt:with-lock-held ((run-store-lock store))
    (mapcar #'first (sqlite:execute-to-list
                     (store-connection store)
                     "SELECT seed FROM runs WHERE experiment = ? AND variant = ? ORDER BY seed"
                     experiment variant))))

(defun count-runs (store experiment &optional variant)
  "How many runs of the experiment named EXPERIMENT (of VARIANT only, when
given) STORE holds."
  (bt:with-lock-held ((run-store-lock store))
    (if variant
        (sqlite:execute-single (store-connection store)
                               "SELECT count(*) FROM runs WHERE experiment = ? AND variant = ?"
                               experiment variant)
        (sqlite:execute-single (store-connection store)
                               "SELECT count(*) FROM runs WHERE experiment = ?" experiment))))

(defun stored-experiment-names (store)
  "The names of the experiments STORE holds runs of, sorted."
  (bt:with-lock-held ((run-store-lock store))
    (mapcar #'first (sqlite:execute-to-list
                     (store-connection store)
                     "SELECT DISTINCT experiment FROM runs ORDER BY experiment"))))

(defun stored-variants (store experiment)
  "The variants of the experiment named EXPERIMENT that STORE holds runs of, sorted."
  (bt:with-lock-held ((run-store-lock store))
    (mapcar #'first (sqlite:execute-to-list
                     (store-connection store)
                     "SELECT DISTINCT variant FROM runs WHERE experiment = ? ORDER BY variant"
                     experiment))))

(defun stored-runs (store experiment &key variants seeds)
  "The runs of the experiment named EXPERIMENT in STORE, with their metrics,
ordered by variant (in the order of VARIANTS when given, else by name) and then
by seed; only those of VARIANTS and SEEDS (lists) when they are given."
  (let* ((rows (bt:with-lock-held ((run-store-lock store))
                 (let ((connection (store-connection store)))
                   (list (sqlite:execute-to-list
                          connection "SELECT variant, seed, status, failure, wall_seconds, worker
                                      FROM runs WHERE experiment = ?" experiment)
                         (sqlite:execute-to-list
                          connection "SELECT variant, seed, name, value FROM metrics
                                      WHERE experiment = ? ORDER BY rowid" experiment)))))
         (metrics (make-hash-table :test #'equal))
         (seed-set (when seeds (alexandria:alist-hash-table
                               (mapcar (lambda (seed) (cons seed t)) seeds)))))
    (loop for (variant seed name value) in (second rows)
          do (push (metric-key name) (gethash (cons variant seed) metrics))
             (push value (gethash (cons variant seed) metrics)))
    (flet ((variant-rank (variant)
             (if variants (position variant variants :test #'string=) 0)))
      (sort (loop for (variant seed status failure wall-seconds worker) in (first rows)
                  when (and (or (null variants) (member variant variants :test #'string=))
                            (or (null seeds) (gethash seed seed-set)))
                    collect (make-run :experiment-name experiment :variant variant :seed seed
                                      :status (alexandria:make-keyword (string-upcase status))
                                      :failure failure
                                      :wall-seconds (float wall-seconds 1d0)
                                      :metrics (reverse (gethash (cons variant seed) metrics))
                                      :worker worker))
            (lambda (a b)
              (let ((rank-a (variant-rank (run-variant a)))
                    (rank-b (variant-rank (run-variant b))))
                (cond ((/= rank-a rank-b) (< rank-a rank-b))
                      ((string/= (run-variant a) (run-variant b))
                       (string< (run-variant a) (run-variant b)))
                      (t (< (run-seed a) (run-seed b))))))))))

(defun merge-run-stores (target sources)
  "Copy into the run store TARGET (an open store) every run, with its metrics,
of the store files SOURCES (pathname designators, e.g. the OUT/runs.sqlite of
each shard) that TARGET does not have yet.  Returns how many runs it added."
  (let ((added 0))
    (dolist (source sources added)
      (let ((source (uiop:native-namestring
                     (or (probe-file source)
                         (error "merge-run-stores: there is no run store ~a." source)))))
        (bt:with-lock-held ((run-store-lock target))
          (let ((connection (store-connection target)))
            (sqlite:execute-non-query connection "ATTACH DATABASE ? AS source" source)
            (unwind-protect
                 (let ((committed nil))
                   (sqlite:execute-non-query connection "BEGIN IMMEDIATE")
                   (unwind-protect
                        (progn
                          ;; The metrics first, while the runs they belong to
                          ;; are still missing from the target.
                          (sqlite:execute-non-query
                           connection
                           "INSERT INTO main.metrics (experiment, variant, seed, name, value)
                            SELECT m.experiment, m.variant, m.seed, m.name, m.value
                            FROM source.metrics m
                            WHERE NOT EXISTS (SELECT 1 FROM main.runs r
                                              WHERE r.experiment = m.experiment
                                                AND r.variant = m.variant AND r.seed = m.seed)
                            ORDER BY m.rowid")
                          (sqlite:execute-non-query
                           connection
                           "INSERT OR IGNORE INTO main.runs (experiment, variant, seed, status,
                                   failure, wall_seconds, worker, finished_at)
                            SELECT experiment, variant, seed, status, failure, wall_seconds,
                                   worker, finished_at FROM source.runs")
                          (incf added (sqlite:execute-single connection "SELECT changes()"))
                          (setf committed t))
                     (sqlite:execute-non-query connection
                                               (if committed "COMMIT" "ROLLBACK"))))
              (sqlite:execute-non-query connection "DETACH DATABASE source"))))))))
