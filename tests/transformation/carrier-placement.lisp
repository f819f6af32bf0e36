;;;; Tests of src/transformation/carrier-placement.lisp: the tray-rule's carrier goes down at the edge of the surface under a pose.

(in-package #:cram-xform.transformation.tests)

(def-suite carrier-placement :in transformation
  :description "Where the tray-rule puts the carrier down.")

(in-suite carrier-placement)

(test the-carrier-goes-down-at-the-edge-of-the-surface-under-the-pose
  (cram-xform.scenarios:with-scenario-world ((scenario-of 3 4))
    (let* ((near (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector -0.93d0 1.42d0 0.88d0)
                                          (cl-tf:make-identity-rotation)))
           (?near near)
           (location (desig:a location (carrier-edge-near ?near)))
           (pose (desig:reference location)))
      (is (cl-tf:v= (cl-tf:origin (pp-plans:carrier-edge-pose :tray "kitchen_island_surface" -0.93d0 1.42d0))
                    (cl-tf:origin pose))
          "the island is the surface whose edge is nearest")
      (is (< (abs (- 1.42d0 (cl-tf:y (cl-tf:origin pose)))) 1d-9))
      (let* ((?far (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector 1.5d0 0.3d0 0.88d0)
                                            (cl-tf:make-identity-rotation)))
             (counter-pose (desig:reference (desig:a location (carrier-edge-near ?far)))))
        (is (> (cl-tf:x (cl-tf:origin counter-pose)) 1d0) "a pose over the sink counter: its edge")))))
