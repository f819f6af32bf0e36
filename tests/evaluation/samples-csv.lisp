;;;; Tests of samples.csv.

(in-package #:cram-xform.evaluation.tests)

(in-suite evaluation)

(test samples-csv-has-the-thesis-header-and-a-line-per-run
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((path (merge-pathnames "samples.csv" directory)))
      (cram-xform.evaluation:write-samples-csv
       (list (cram-xform.evaluation:make-run
              :experiment-name "walks" :variant "original" :seed 1 :wall-seconds 0.5d0
              :metrics '(:navigation-distance 1.25d0 :gripper-distance 2 :total-distance 3.25d0
                         :actions 7 :error 0 :duration 10 :container-work 0))
             (cram-xform.evaluation:make-run
              :experiment-name "walks" :variant "both, hands" :seed 2 :status :failed
              :failure "slipped" :wall-seconds 1d0))
       path)
      (is (equal '("variant,seed,nav_dist,grip_dist,total_dist,actions,error,duration,container_work,wall_s"
                   "original,1,1.25,2,3.25,7,0,10,0,0.5"
                   "\"both, hands\",2,,,,,1,,,1.0")
                 (read-lines path))))))
