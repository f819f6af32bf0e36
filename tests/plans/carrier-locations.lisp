;;;; Tests of src/plans/carrier-locations.lisp: places on a tray, delivering onto it, and the tray's place at a table's edge, near a pose.

(in-package #:cram-xform.plans.tests)

(def-suite carrier-locations :in plans :description "Places on a carrier.")

(in-suite carrier-locations)

(test a-tray-has-three-free-places-until-something-stands-on-one
  (with-plan-world (:tray)
    (let* ((tray (world-object :tray-1))
           (places (pp-plans:carrier-free-slot-poses tray :milk)))
      ;; Each place in both orientations, the milk's front away from the robot first.
      (is (= (* 2 pp-plans:*carrier-slots*) (length places)))
      (is (cl-tf:v= (cl-tf:origin (first places)) (cl-tf:origin (second places)) 1d-12))
      (is (plusp (cl-tf:x (cl-tf:rotate (cl-tf:orientation (first places)) (cl-tf:make-3d-vector 1 0 0)))))
      (setf (btr:pose (world-object :cup-1))
            (cram-xform.robot:object-relative->map (btr:pose tray) (cram-xform.robot:tray-slot-pose 1 :cup)))
      (is (= (* 2 (1- pp-plans:*carrier-slots*)) (length (pp-plans:carrier-free-slot-poses tray :milk))))
      ;; The place the cup takes counts as free for the cup itself.
      (is (= (* 2 pp-plans:*carrier-slots*)
             (length (pp-plans:carrier-free-slot-poses tray :cup :placed (world-object :cup-1))))))))

(test a-spoon-in-a-tray-s-place-takes-it-though-its-origin-is-level-with-the-tray-s
  (with-plan-world (:tray)
    (let* ((tray (world-object :tray-1))
           (place (cram-xform.robot:object-relative->map (btr:pose tray)
                                                         (cram-xform.robot:tray-slot-pose 0 :spoon)))
           (spoon (cram-xform.robot:spawn-object :spoon-1 :spoon place)))
      (is (< (abs (- (cl-tf:z (cl-tf:origin (btr:pose tray))) (cl-tf:z (cl-tf:origin (btr:pose spoon)))))
             1d-9))
      (let ((free (pp-plans:carrier-free-slot-poses tray :breakfast-cereal)))
        (is (= (* 2 (1- pp-plans:*carrier-slots*)) (length free)))
        (is (notany (lambda (pose) (< (cl-tf:v-dist (cl-tf:origin pose) (cl-tf:origin place)) 0.05d0))
                    free)
            "the spoon's place is not offered to the cereal")))))

(test a-location-on-the-carrier-is-resolved-to-its-first-free-place
  (with-plan-world (:tray)
    (let* ((?tray (desig:an object (type tray) (name :tray-1)))
           (?milk (desig:an object (type milk) (name :milk-1)))
           (location (desig:a location (on-carrier ?tray) (for ?milk))))
      (is (cl-tf:v= (cl-tf:origin (first (pp-plans:carrier-free-slot-poses (world-object :tray-1) :milk)))
                    (cl-tf:origin (desig:reference location)) 1d-9))
      (signals desig:designator-error
        (desig:reference (desig:a location (on-carrier ?tray)))))))

(test a-tray-goes-down-at-the-islands-edge-its-grasp-facing-out
  (with-plan-world (:tray)
    (let ((pose (pp-plans:carrier-edge-pose :tray "kitchen_island_surface" -0.95d0 1.6d0)))
      ;; The island's edge on the corridor side is at x -0.668.
      (is (< -0.9d0 (cl-tf:x (cl-tf:origin pose)) -0.75d0))
      (is (< (abs (- 1.6d0 (cl-tf:y (cl-tf:origin pose)))) 1d-9))
      ;; The tray's +x, its rim grasp's approach, points away from the corridor.
      (is (< (cl-tf:x (cl-tf:rotate (cl-tf:orientation pose) (cl-tf:make-3d-vector 1 0 0))) -0.99d0)))))

(test a-carrier-goes-down-at-the-edge-of-the-surface-under-the-pose
  (with-plan-world (:tray)
    (let* ((?near (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector -0.93d0 1.42d0 0.88d0)
                                           (cl-tf:make-identity-rotation)))
           (pose (desig:reference (desig:a location (carrier-edge-near ?near)))))
      (is (cl-tf:v= (cl-tf:origin (pp-plans:carrier-edge-pose :tray "kitchen_island_surface" -0.93d0 1.42d0))
                    (cl-tf:origin pose))
          "the island is the surface whose edge is nearest")
      (is (< (abs (- 1.42d0 (cl-tf:y (cl-tf:origin pose)))) 1d-9))
      (let* ((?tray (desig:an object (type tray)))
             (?far (cl-tf:make-pose-stamped "map" 0d0 (cl-tf:make-3d-vector 1.5d0 0.3d0 0.88d0)
                                            (cl-tf:make-identity-rotation)))
             (counter-pose (desig:reference (desig:a location (carrier-edge-near ?far) (for ?tray)))))
        (is (> (cl-tf:x (cl-tf:origin counter-pose)) 1d0) "a pose over the sink counter: its edge")
        (is (cl-tf:v= (cl-tf:origin (pp-plans:carrier-edge-near :tray ?far)) (cl-tf:origin counter-pose)))))))

(test objects-delivered-onto-the-tray-travel-with-it-to-the-island
  (with-plan-world (:tray)
    (let ((?tray (desig:an object (type tray)))
          (?counter (counter-location)))
      (with-plan-run (value tree failure)
          (progn
            (exe:perform (desig:an action (type searching) (object ?tray) (location ?counter)))
            (dolist (?type '(:breakfast-cereal :milk))
              (let ((?object (desig:an object (type ?type))))
                (exe:perform (desig:an action (type fetching) (object ?object) (location ?counter)))
                (exe:perform (desig:an action (type delivering) (object ?object)
                                       (target (desig:a location (on-carrier ?tray) (for ?object)))))))
            (let ((?edge (pp-plans:carrier-edge-pose :tray "kitchen_island_surface" -0.9d0 1.6d0)))
              (exe:perform (desig:an action (type transporting) (object ?tray) (location ?counter)
                                     (target (desig:a location (pose ?edge)))))))
        (is (null failure))
        (let ((world btr:*current-bullet-world*))
          (dolist (name '(:breakfast-cereal-1 :milk-1))
            (let ((origin (cl-tf:origin (btr:pose (world-object name)))))
              ;; On the tray, on the island, standing on their own.
              (is (< (cl-tf:x origin) -0.668d0) "~a is not over the island" name)
              (is (< (abs (- 1.6d0 (cl-tf:y origin))) 0.25d0))
              (is (null (btr:object-attachment (world-object name))))
              (is (btr:stable-p world name))))
          (is (null (pp-plans:held-object :right)))
          (is (null (pp-plans:held-object :left))))))))
