;;;; The runner's options from the environment: OUT, WORKERS, SHARD, SAMPLES and SEED, as `make eval' passes them.

(in-package #:cram-xform.evaluation)

(defun environment-value (name)
  "The value of the environment variable NAME, or NIL when it is unset or empty."
  (let ((value (uiop:getenv name)))
    (when (and value (plusp (length (string-trim " " value))))
      (string-trim " " value))))

(defun environment-integer (name minimum)
  "The environment variable NAME as an integer of at least MINIMUM, or NIL when
unset; an `experiment-error' naming the variable when it is something else."
  (alexandria:when-let ((value (environment-value name)))
    (let ((integer (ignore-errors (parse-integer value))))
      (unless (and integer (>= integer minimum))
        (experiment-error "~a=~a is not an integer of at least ~d." name value minimum))
      integer)))

(defun run-options-from-environment (&key (out "results") (workers 2) (seed 1))
  "The runner's options as `make eval' passes them in the environment, as a
property list: :out (OUT, a directory pathname; by default OUT), :workers
(WORKERS, default WORKERS), :shard (SHARD, `k/n', checked, or NIL), :samples
(SAMPLES, or NIL when unset, so that the experiment's own default applies) and
:seed (SEED, the first seed, default SEED).  A malformed value is an
`experiment-error' naming its variable."
  (let ((shard (environment-value "SHARD")))
    (when shard
      (parse-shard shard))
    (list :out (output-directory
                (uiop:parse-native-namestring (or (environment-value "OUT") out)))
          :workers (or (environment-integer "WORKERS" 0) workers)
          :shard shard
          :samples (environment-integer "SAMPLES" 1)
          :seed (or (environment-integer "SEED" 0) seed))))

(defun scenario-options-from-environment ()
  "The experiment's options as `make eval' passes them in the environment, as
a property list: :scenario (SCENARIO, default 1), :items (ITEMS, default 4)
and :rules (RULES, a string of rule names separated by commas, spaces or `+',
or NIL when unset).  A malformed value is an `experiment-error' naming its
variable."
  (list :scenario (or (environment-integer "SCENARIO" 1) 1)
        :items (or (environment-integer "ITEMS" 1) 4)
        :rules (environment-value "RULES")))

(defun merge-sources-from-environment ()
  "The directories `make merge' combines: FROM, separated by spaces or
commas; an `experiment-error' when FROM is unset."
  (let ((from (environment-value "FROM")))
    (unless from
      (experiment-error "FROM is unset: name the directories to merge, FROM=\"dir-1 dir-2\"."))
    (remove "" (cl-ppcre:split "[,\\s]+" from) :test #'string=)))
