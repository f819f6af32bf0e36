;;;; Where the tray-rule's carrier is put down: (a location (carrier-edge-near ?pose) (for ?carrier)), the edge of the surface under the pose.

(in-package #:cram-xform.transformation)

;;; A tray held by its rim goes down at a table's edge, its grasped end out
;;; over the edge (pp-plans:carrier-edge-pose).  The tray-rule knows, from
;;; the plan, where the objects should have gone, but not which table that
;;; is: the plan gives its targets as poses.  So the tray's target is a
;;; location resolved at run time, in the run's world: the edge nearest the
;;; pose, of the surface (of desig:*surface-types*) whose edge is nearest.

(defun world-surface-links ()
  "The surface links of desig:*surface-types* that the current world has."
  (remove-if-not (lambda (link)
                   (handler-case (desig:find-surface link)
                     (desig:designator-error () nil)))
                 (remove-duplicates (loop for (nil . links) in desig:*surface-types* append links)
                                    :test #'string=)))

(defun carrier-edge-near (carrier-type pose)
  "The pose at which a carrier of CARRIER-TYPE goes down at the edge nearest
POSE of the surface under it (the surface whose edge is nearest), or NIL when
the world has no surface."
  (let ((x (cl-tf:x (cl-tf:origin pose)))
        (y (cl-tf:y (cl-tf:origin pose)))
        (best nil)
        (best-distance nil))
    (dolist (link (world-surface-links) best)
      (let* ((edge (pp-plans:carrier-edge-pose carrier-type link x y))
             (distance (sqrt (+ (expt (- (cl-tf:x (cl-tf:origin edge)) x) 2)
                                (expt (- (cl-tf:y (cl-tf:origin edge)) y) 2)))))
        (when (or (null best-distance) (< distance best-distance))
          (setf best edge
                best-distance distance))))))

(defun carrier-edge-location-generator (designator)
  "The solution of (a location (carrier-edge-near ?pose) (for ?carrier)):
where the carrier ?CARRIER (an object designator; by default one of
`*carrier-type*') goes down at the edge of the surface under ?POSE, nearest
?POSE."
  (let ((pose (desig:desig-prop-value designator :carrier-edge-near)))
    (when pose
      (let* ((carrier (desig:desig-prop-value designator :for))
             (type (or (and (typep carrier 'desig:object-designator)
                            (desig:desig-prop-value carrier :type))
                       *carrier-type*))
             (edge (carrier-edge-near type pose)))
        (and edge (list edge))))))

(desig:register-location-generator 'carrier-edge-location-generator 'carrier-edge-location-generator
                                   :priority 15 :properties '(:carrier-edge-near :for)
                                   :documentation "(carrier-edge-near ?pose) (for ?carrier): where
the carrier goes down at the edge of the surface under ?pose, nearest ?pose.")
