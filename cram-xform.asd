;;;; cram-xform.asd -- the systems: one per layer, the whole library, and the tests.
;;;;
;;;; Each layer of DESIGN.md is a small system of its own (cram-xform/<layer>) so
;;;; that it can be loaded and tested without the layers above it.  Every file of
;;;; ours is compiled with warnings, style warnings included, turned into errors.

(defun cram-xform-strict-compilation (thunk)
  "Call THUNK, the compilation of one of our files, so that any warning it
signals, style warnings included, fails the build and names the file.
Redefinitions are left alone, so that a file can be recompiled at the REPL."
  (handler-bind ((warning
                   (lambda (condition)
                     (unless (typep condition 'sb-kernel:redefinition-warning)
                       (error "Compiler warning in ~a:~%~a"
                              (or *compile-file-truename* *load-truename*)
                              condition)))))
    (funcall thunk)))

;;; The layers, bottom to top.

(defsystem "cram-xform/utilities"
  :description "Lazy lists, binding helpers and small utilities (nickname cut)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria")
  :pathname "src/utilities/"
  :serial t
  :components ((:file "package")
               (:file "lazy-lists")
               (:file "bindings")))

(defsystem "cram-xform/transforms"
  :description "3D vectors, quaternions, transforms and poses (nickname cl-tf)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria")
  :pathname "src/transforms/"
  :serial t
  :components ((:file "package")
               (:file "conditions")
               (:file "printing")
               (:file "3d-vector")
               (:file "quaternion")
               (:file "coordinates")
               (:file "transform")
               (:file "pose")
               (:file "stamped")))

(defsystem "cram-xform/ffi"
  :description "CFFI bindings to the bullet-wrapper shared library."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cffi" "trivial-garbage")
  :pathname "src/ffi/"
  :serial t
  :components ((:file "package")
               (:file "library")
               (:file "status")
               (:file "bindings")
               ;; physics and rendering
               (:file "foreign-resources")
               (:file "physics-worlds")
               (:file "physics-bodies")
               (:file "physics-queries")
               (:file "rendering")
               ;; URDF and kinematics
               (:file "kinematic-model")
               (:file "urdf-description")))

(defsystem "cram-xform/world"
  :description "The projection world over Bullet: objects, URDF robots, queries,
rendering (nickname btr)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "bordeaux-threads" "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/ffi")
  :pathname "src/world/"
  :serial t
  :components ((:file "package")
               (:file "conditions")
               (:file "poses")
               (:file "world")
               (:file "shapes")
               (:file "objects")
               (:file "attachments")
               (:file "robot-model")
               (:file "world-state")
               (:file "simulation")
               (:file "contacts")
               (:file "png")
               (:file "rendering")
               (:file "visibility")))

(defsystem "cram-xform/language"
  :description "The plan language, the task tree and the execution trace
(nickname cpl)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "bordeaux-threads" "cram-xform/utilities")
  :pathname "src/language/"
  :serial t
  :components ((:file "package")
               (:file "clocks")
               (:file "task-tree")
               (:file "observers")
               (:file "failures")
               (:file "execution")
               (:file "failure-handling")
               (:file "cram-functions")
               (:file "top-level")
               (:file "plan-macros")
               (:file "code-replacement")
               (:file "tree-edits")
               (:file "common-failures")
               (:file "perform")
               (:file "trace-file")
               (:file "dot-export")
               (:file "outline")))

(defsystem "cram-xform/prolog"
  :description "The embedded Prolog: unification, the prover, fact groups,
built-ins."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/utilities")
  :pathname "src/prolog/"
  :serial t
  :components ((:file "package")
               (:file "conditions")
               (:file "unify")
               (:file "machine")
               (:file "terms")
               (:file "predicates")
               (:file "compiler")
               (:file "handlers")
               (:file "fact-groups")
               (:file "query")
               (:file "query-check")
               (:file "library")))

(defsystem "cram-xform/designators"
  :description "Object, location, action and motion designators (nickname desig)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/ffi" "cram-xform/prolog" "cram-xform/language"
               "cram-xform/world")
  :pathname "src/designators/"
  :serial t
  :components ((:file "package")
               (:file "designator")
               (:file "designator-macros")
               (:file "object-designator")
               (:file "location-designator")
               (:file "world-geometry")
               (:file "pose-locations")
               (:file "costmap")
               (:file "costmap-locations")
               (:file "surface-locations")
               (:file "base-collision")
               (:file "action-designator")
               (:file "motion-designator")
               (:file "facts")
               (:file "pose-trace")
               (:file "designator-trace")
               (:file "parameter-labels")))

(defsystem "cram-xform/reasoning"
  :description "Prolog predicates over the task tree and the world, with
Lisp-side indexes."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/prolog" "cram-xform/language" "cram-xform/designators")
  :pathname "src/reasoning/"
  :serial t
  :components ((:file "package")
               (:file "task-designators")
               (:file "task-facts")
               (:file "task-tree-index")
               (:file "tree-predicates")
               (:file "action-predicates")))

(defsystem "cram-xform/robot"
  :description "The PR2's knowledge and the projected robot's process modules."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/ffi" "cram-xform/world" "cram-xform/language"
               "cram-xform/prolog" "cram-xform/designators")
  :pathname "src/robot/"
  :serial t
  :components ((:file "package")
               (:file "robot-description")
               (:file "arms")
               (:file "robot-state")
               (:file "inverse-kinematics")
               (:file "object-types")
               (:file "grasps")
               (:file "kitchen")
               (:file "world-robot")
               (:file "grippers")
               (:file "robot-collisions")
               (:file "reachability")
               (:file "projection-clock")
               (:file "time-model")
               (:file "motion-records")
               (:file "process-modules")
               (:file "motion-designators")
               (:file "navigation")
               (:file "torso")
               (:file "ptu")
               (:file "perception")
               (:file "gripper-module")
               (:file "arm-module")
               (:file "environment-module")
               (:file "projected-robot")
               (:file "location-validators")))

(defsystem "cram-xform/plans"
  :description "Action groundings and the pick-and-place plans (nicknames exe
extensions, pp-plans)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/ffi" "cram-xform/world" "cram-xform/language"
               "cram-xform/prolog" "cram-xform/designators" "cram-xform/robot")
  :pathname "src/plans/"
  :serial t
  :components ((:file "package")
               (:file "robot-knowledge")
               (:file "time-accounting")
               (:file "atomic-actions")
               (:file "searching")
               (:file "manipulation-poses")
               (:file "picking-up")
               (:file "placing")
               (:file "fetching")
               (:file "delivering")
               (:file "transporting")
               (:file "containers")
               (:file "carrier-locations")
               (:file "action-groundings")))

(defsystem "cram-xform/transformation"
  :description "The transformation rule registry and the three rules (nickname plt)."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/language" "cram-xform/prolog" "cram-xform/designators"
               "cram-xform/reasoning" "cram-xform/plans" "sb-introspect")
  :pathname "src/transformation/"
  :serial t
  :components ((:file "package")
               (:file "conditions")
               (:file "rule-registry")
               (:file "top-level-plan")
               (:file "rule-applications")
               (:file "transformation-predicates")
               (:file "apply-rules")
               (:file "transformation-pictures")
               (:file "rule-support")
               (:file "both-hands-rule")
               (:file "tray-rule")
               (:file "environment-rule")))

(defsystem "cram-xform/evaluation"
  :description "Metrics, statistics, the batch runner, its store and its reports."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "bordeaux-threads" "cl-ppcre" "sqlite" "sb-posix"
               "cram-xform/utilities" "cram-xform/transforms"
               "cram-xform/language" "cram-xform/designators" "cram-xform/robot"
               "cram-xform/transformation" "cram-xform/scenarios")
  :pathname "src/evaluation/"
  :serial t
  :components ((:file "package")
               (:file "metrics")
               (:file "statistics")
               (:file "experiment")
               (:file "run")
               (:file "output-directory")
               (:file "run-store")
               (:file "number-text")
               (:file "summary")
               (:file "samples-csv")
               (:file "summary-json")
               (:file "report-table")
               (:file "plots")
               (:file "reports")
               (:file "thesis-comparison")
               (:file "worker")
               (:file "progress")
               (:file "runner")
               (:file "memory-profile")
               (:file "run-options")
               (:file "scenario-experiment")
               (:file "thesis-experiments")))

(defsystem "cram-xform/scenarios"
  :description "The thesis' scenarios 1 to 3 and the experiments built on them."
  :around-compile cram-xform-strict-compilation
  :depends-on ("alexandria" "cram-xform/transforms" "cram-xform/world" "cram-xform/language"
               "cram-xform/designators" "cram-xform/robot" "cram-xform/plans"
               "cram-xform/transformation")
  :pathname "scenarios/"
  :serial t
  :components ((:file "package")
               (:file "scenario")
               (:file "scenario-world")
               (:file "goal-check")
               (:file "pictures")
               (:file "scenario-run")
               (:file "thesis-scenarios")))

(defsystem "cram-xform"
  :description "Plan transformation for everyday robot manipulation: a PR2 in a
kitchen, projected in Bullet, reasoning over its task tree with an embedded
Prolog and rewriting its own plans with transformation rules."
  :version "0.1.0"
  :license "BSD-3-Clause"
  :depends-on ("cram-xform/utilities" "cram-xform/transforms" "cram-xform/ffi"
               "cram-xform/world" "cram-xform/language" "cram-xform/prolog"
               "cram-xform/designators" "cram-xform/reasoning" "cram-xform/robot"
               "cram-xform/plans" "cram-xform/transformation"
               "cram-xform/evaluation" "cram-xform/scenarios")
  :in-order-to ((test-op (test-op "cram-xform/tests"))))

;;; The tests: one system per layer, mirroring src/ file by file.

(defsystem "cram-xform/tests/core"
  :description "The root FiveAM suite, fixtures and the reporting runner."
  :around-compile cram-xform-strict-compilation
  :depends-on ("fiveam" "alexandria")
  :pathname "tests/core/"
  :serial t
  :components ((:file "package")
               (:file "runner")))

(defsystem "cram-xform/tests/utilities"
  :description "Tests of the utilities layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/utilities")
  :pathname "tests/utilities/"
  :serial t
  :components ((:file "package")
               (:file "lazy-lists")
               (:file "bindings")))

(defsystem "cram-xform/tests/transforms"
  :description "Tests of the transforms layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/transforms")
  :pathname "tests/transforms/"
  :serial t
  :components ((:file "package")
               (:file "conditions")
               (:file "printing")
               (:file "3d-vector")
               (:file "quaternion")
               (:file "coordinates")
               (:file "transform")
               (:file "pose")
               (:file "stamped")))

(defsystem "cram-xform/tests/ffi"
  :description "Tests of the ffi layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/ffi")
  :pathname "tests/ffi/"
  :serial t
  :components ((:file "package")
               ;; physics and rendering
               (:file "foreign-resources")
               (:file "physics-worlds")
               (:file "physics-bodies")
               (:file "physics-queries")
               (:file "rendering")
               ;; URDF and kinematics
               (:file "urdf-description")
               (:file "kinematic-model")))

(defsystem "cram-xform/tests/world"
  :description "Tests of the world layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/world")
  :pathname "tests/world/"
  :serial t
  :components ((:file "package")
               (:file "world")
               (:file "conditions")
               (:file "poses")
               (:file "shapes")
               (:file "objects")
               (:file "attachments")
               (:file "robot-model")
               (:file "world-state")
               (:file "simulation")
               (:file "contacts")
               (:file "png")
               (:file "rendering")
               (:file "visibility")))

(defsystem "cram-xform/tests/language"
  :description "Tests of the language layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/language")
  :pathname "tests/language/"
  :serial t
  :components ((:file "package")
               (:file "perform")
               (:file "tree-edits")
               (:file "failure-handling")
               (:file "trace-file")
               (:file "clocks")
               (:file "task-tree")
               (:file "observers")
               (:file "failures")
               (:file "execution")
               (:file "cram-functions")
               (:file "top-level")
               (:file "plan-macros")
               (:file "code-replacement")
               (:file "common-failures")
               (:file "dot-export")
               (:file "outline")))

(defsystem "cram-xform/tests/prolog"
  :description "Tests of the prolog layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/prolog")
  :pathname "tests/prolog/"
  :serial t
  :components ((:file "package")
               (:file "conditions")
               (:file "unify")
               (:file "machine")
               (:file "terms")
               (:file "predicates")
               (:file "compiler")
               (:file "handlers")
               (:file "fact-groups")
               (:file "query")
               (:file "query-check")
               (:file "library")))

(defsystem "cram-xform/tests/designators"
  :description "Tests of the designators layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/designators")
  :pathname "tests/designators/"
  :serial t
  :components ((:file "package")
               (:file "fixtures")
               (:file "designator")
               (:file "designator-macros")
               (:file "object-designator")
               (:file "location-designator")
               (:file "world-geometry")
               (:file "pose-locations")
               (:file "costmap")
               (:file "surface-locations")
               (:file "costmap-locations")
               (:file "base-collision")
               (:file "action-designator")
               (:file "motion-designator")
               (:file "facts")
               (:file "pose-trace")
               (:file "designator-trace")
               (:file "parameter-labels")))

(defsystem "cram-xform/tests/reasoning"
  :description "Tests of the reasoning layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/reasoning")
  :pathname "tests/reasoning/"
  :serial t
  :components ((:file "package")
               (:file "task-designators")
               (:file "task-facts")
               (:file "task-tree-index")
               (:file "tree-predicates")
               (:file "action-predicates")))

(defsystem "cram-xform/tests/robot"
  :description "Tests of the robot layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/robot")
  :pathname "tests/robot/"
  :serial t
  :components ((:file "package")
               (:file "arms")
               (:file "inverse-kinematics")
               (:file "object-types")
               (:file "grasps")
               (:file "world-robot")
               (:file "grippers")
               (:file "reachability")
               (:file "projection-fixtures")
               (:file "projection-clock")
               (:file "time-model")
               (:file "motion-records")
               (:file "process-modules")
               (:file "navigation")
               (:file "torso")
               (:file "ptu")
               (:file "perception")
               (:file "gripper-module")
               (:file "arm-module")
               (:file "environment-module")
               (:file "projected-robot")
               (:file "location-validators")))

(defsystem "cram-xform/tests/plans"
  :description "Tests of the plans layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/plans" "cram-xform/reasoning")
  :pathname "tests/plans/"
  :serial t
  :components ((:file "package")
               (:file "fixtures")
               (:file "robot-knowledge")
               (:file "time-accounting")
               (:file "atomic-actions")
               (:file "searching")
               (:file "manipulation-poses")
               (:file "picking-up")
               (:file "placing")
               (:file "fetching")
               (:file "delivering")
               (:file "transporting")
               (:file "containers")
               (:file "carrier-locations")
               (:file "action-groundings")))

(defsystem "cram-xform/tests/transformation"
  :description "Tests of the transformation layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/transformation" "cram-xform/scenarios")
  :pathname "tests/transformation/"
  :serial t
  :components ((:file "package")
               (:file "fixtures")
               (:file "test-rules")
               (:file "rule-registry")
               (:file "top-level-plan")
               (:file "rule-applications")
               (:file "transformation-predicates")
               (:file "apply-rules")
               (:file "transformation-pictures")
               (:file "rule-support")
               (:file "both-hands-rule")
               (:file "tray-rule")
               (:file "environment-rule")))

(defsystem "cram-xform/tests/evaluation"
  :description "Tests of the evaluation layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/evaluation" "cl-csv" "cl-ppcre" "yason")
  :pathname "tests/evaluation/"
  :serial t
  :components ((:file "package")
               (:file "random-walk-experiment")
               (:file "metrics")
               (:file "statistics")
               (:file "experiment")
               (:file "run")
               (:file "output-directory")
               (:file "run-store")
               (:file "number-text")
               (:file "summary")
               (:file "samples-csv")
               (:file "summary-json")
               (:file "report-table")
               (:file "plots")
               (:file "reports")
               (:file "thesis-comparison")
               (:file "worker")
               (:file "progress")
               (:file "runner")
               (:file "memory-profile")
               (:file "run-options")
               (:file "scenario-experiment")
               (:file "thesis-experiments")))

(defsystem "cram-xform/tests/scenarios"
  :description "Tests of the scenarios layer."
  :around-compile cram-xform-strict-compilation
  :depends-on ("cram-xform/tests/core" "cram-xform/scenarios")
  :pathname "tests/scenarios/"
  :serial t
  :components ((:file "package")
               (:file "fixtures")
               (:file "scenario")
               (:file "scenario-world")
               (:file "goal-check")
               (:file "pictures")
               (:file "scenario-run")
               (:file "thesis-scenarios")))

(defsystem "cram-xform/tests"
  :description "Every test of cram-xform; test-op runs them and reports
`N passed, N failed'."
  :depends-on ("cram-xform/tests/core"
               "cram-xform/tests/utilities"
               "cram-xform/tests/transforms"
               "cram-xform/tests/ffi"
               "cram-xform/tests/world"
               "cram-xform/tests/language"
               "cram-xform/tests/prolog"
               "cram-xform/tests/designators"
               "cram-xform/tests/reasoning"
               "cram-xform/tests/robot"
               "cram-xform/tests/plans"
               "cram-xform/tests/transformation"
               "cram-xform/tests/evaluation"
               "cram-xform/tests/scenarios")
  :perform (test-op (operation component)
             (declare (ignore operation component))
             (uiop:symbol-call :cram-xform.tests :run-tests-and-report)))
