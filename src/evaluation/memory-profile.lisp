;;;; A worker's memory over many consecutive runs: whether runs leave garbage that is never freed.
;;;;
;;;; The thesis' REPL gave out after a number of runs because the execution
;;;; traces piled up.  `worker-memory-profile' runs one worker process through
;;;; many samples and asks it, at checkpoints, for its memory after a full
;;;; garbage collection; a heap that keeps growing from checkpoint to
;;;; checkpoint is a leak.

(in-package #:cram-xform.evaluation)

(defun worker-memory-profile (experiment &key (variant (first (experiment-variants experiment)))
                                              (seeds (experiment-seeds experiment))
                                              (samples (mapcar (lambda (seed) (list variant seed))
                                                               seeds))
                                              (checkpoints (list (length samples)))
                                              (log-path (merge-pathnames
                                                         "cram-xform-memory-profile.log"
                                                         (uiop:temporary-directory))))
  "Run the samples of VARIANT of EXPERIMENT for SEEDS (or SAMPLES, a list of
(variant seed), when given), in order, on one fresh worker process (logging
to LOG-PATH), without storing them; after as many runs as each of
CHECKPOINTS (increasing counts), ask it for its memory.  Returns a list of
property lists (:runs :resident-mb :heap-mb), one per checkpoint."
  (let ((*compile-verbose* nil) (*compile-print* nil))
    (asdf:load-systems* (experiment-systems experiment)))
  (let ((worker (start-worker experiment log-path))
        (remaining (sort (copy-list checkpoints) #'<)))
    (unwind-protect
         (loop for (variant seed) in samples
               for runs from 1
               while remaining
               do (worker-run worker variant seed)
               when (= runs (first remaining))
                 collect (progn (pop remaining) (worker-status worker)))
      (stop-worker worker))))
