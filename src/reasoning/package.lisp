;;;; The reasoning layer's package: Prolog predicates over the task tree and the world.

(defpackage #:cram-xform.reasoning
  (:use #:cl)
  (:nicknames)
  (:export
   ;; what a task did, read off its designator
   #:*location-distance-threshold*
   #:task-designator #:task-action-type #:task-location-description
   #:task-object-description #:task-target-pose
   ;; the Lisp-side index
   #:find-task-tree #:task-tree-index #:tasks-of-type #:tasks-with-location
   #:tasks-with-object #:task-at-path #:indexed-task-path))
