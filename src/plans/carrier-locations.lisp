;;;; Locations on and of a carrier (a tray): (a location (on-carrier ?tray) (for ?object) [(slot n)]), the free places of the tray for that object; (a location (carrier-edge-near ?pose) (for ?tray)), where the tray goes down.

(in-package #:cram-xform.plans)

;;; A tray has places for upright objects (cram-xform.robot:tray-slot-pose);
;;; the solutions are the poses, in the map, of the places no other object
;;; stands on, in order, for an object of the (for ...) object's type, each
;;; in both orientations that keep its footprint.  The
;;; carrier is an object designator (resolved: the tray was seen), a world
;;; object or its name.  Delivering to such a location puts the object on the
;;; tray, where the grippers process module attaches it, so that it travels
;;; with the tray.

(defparameter *carrier-slots* 3
  "The number of places a carrier has, as cram-xform.robot:tray-slot-pose numbers them.")

(defparameter *slot-clearance* 0.05d0
  "How close (m, in the plane) another object's origin may come to a place's
centre before the place counts as taken.")

(defun location-error (designator control &rest arguments)
  "Signal a designator error about the location DESIGNATOR."
  (error 'desig:designator-error :designator designator
                                 :description (apply #'format nil control arguments)))

(defun named-world-object (value)
  "The world object VALUE names: an object designator, a world object or a name; or NIL."
  (typecase value
    (desig:object-designator (object-world-object value))
    (btr:object value)
    (t (and value btr:*current-bullet-world* (btr:object btr:*current-bullet-world* value)))))

(defun slot-taken-p (carrier placed pose)
  "True when an item other than CARRIER and PLACED stands on CARRIER within
`*slot-clearance*' of POSE's centre."
  (let ((center (cl-tf:origin pose)))
    (some (lambda (object)
            (and (typep object 'btr:item)
                 (not (eq object carrier))
                 (not (eq object placed))
                 (let ((origin (cl-tf:origin (btr:pose object))))
                   (< (sqrt (+ (expt (- (cl-tf:x origin) (cl-tf:x center)) 2)
                               (expt (- (cl-tf:y origin) (cl-tf:y center)) 2)))
                      *slot-clearance*))
                 (cram-xform.robot:stands-on-p object carrier)))
          (btr:objects (btr:world carrier)))))

(defun facing-away-first (pose from)
  "POSE and POSE turned half round, the one whose x axis points away from the
point FROM first: an object put down with its front away from the robot is
taken by its front grasp as it was picked up."
  (let* ((turned (turned-half-round pose))
         (away (cl-tf:v- (cl-tf:origin pose) from))
         (x-axis (cl-tf:rotate (cl-tf:orientation pose) (cl-tf:make-3d-vector 1 0 0))))
    (if (minusp (+ (* (cl-tf:x away) (cl-tf:x x-axis)) (* (cl-tf:y away) (cl-tf:y x-axis))))
        (list (pose-in-map turned) pose)
        (list pose (pose-in-map turned)))))

(defun carrier-free-slot-poses (carrier type &key placed slot)
  "The poses-stamped in the map of the places of the world object CARRIER on
which no item other than PLACED stands, for an object of TYPE; only place
SLOT when given.  Each place comes twice, the object turned either way round
(its footprint is the same), the one facing away from the robot first."
  (let ((robot (btr:object (btr:world carrier) desig:*robot-name*)))
    (loop for index in (if slot (list slot) (alexandria:iota *carrier-slots*))
          for pose = (pose-in-map (cram-xform.robot:object-relative->map
                                   (btr:pose carrier) (cram-xform.robot:tray-slot-pose index type)))
          unless (slot-taken-p carrier placed pose)
            append (if robot
                       (facing-away-first pose (cl-tf:origin (btr:pose robot)))
                       (list pose (pose-in-map (turned-half-round pose)))))))

(defun carrier-location-generator (designator)
  "The solutions of (a location (on-carrier ?carrier) (for ?object) [(slot n)]):
the free places of the carrier for the object, in order."
  (let ((carrier-value (desig:desig-prop-value designator :on-carrier)))
    (when carrier-value
      (let* ((carrier (or (named-world-object carrier-value)
                          (location-error designator "The carrier ~a is no object of the world (was it perceived?)"
                                          carrier-value)))
             (placed-value (desig:desig-prop-value designator :for))
             (placed (named-world-object placed-value))
             (type (or (and (typep placed-value 'desig:object-designator)
                            (desig:desig-prop-value placed-value :type))
                       (and placed (btr:item-type placed))
                       (location-error designator "A place on a carrier needs (for ?object) with the object's type"))))
        (carrier-free-slot-poses carrier type :placed placed
                                              :slot (desig:desig-prop-value designator :slot))))))

(desig:register-location-generator 'carrier-location-generator 'carrier-location-generator
                                   :priority 15 :properties '(:on-carrier :for :slot)
                                   :documentation "(on-carrier ?tray) (for ?object) [(slot n)]:
the free places of the tray for the object.")

;;; A carrier held by its rim cannot be put down flat in the middle of a
;;; table: the finger under the rim would be inside the table.  It goes down
;;; at the table's edge instead, its grasped end out over the edge.

(defparameter *carrier-edge-clearance* 0.04d0
  "How far (m) beyond the table's edge the grasp point of a carrier put down
at the edge lies: the finger pads reach 0.028 m past the grasp point.")

(defun surface-box-frame (link-name)
  "The pose in the map of the centre of the collision box of the kitchen link
LINK-NAME, and the box's x and y sizes, as three values."
  (let* ((environment (or (find-if (lambda (object)
                                     (and (typep object 'btr:robot-object)
                                          (member link-name (btr:link-names object) :test #'string=)))
                                   (btr:objects btr:*current-bullet-world*))
                          (error "No environment of the world has a link named ~s." link-name)))
         (geometry (or (find :box (ffi:urdf-link-collisions (ffi:find-urdf-link (btr:urdf environment) link-name))
                             :key #'ffi:urdf-geometry-type)
                       (error "The link ~s has no collision box to stand things on." link-name)))
         (center (cl-tf:transform-pose (cl-tf:pose->transform (btr:link-pose environment link-name))
                                       (cl-tf:list->pose (ffi:urdf-geometry-origin geometry)))))
    (destructuring-bind (size-x size-y size-z) (ffi:urdf-geometry-size geometry)
      (declare (ignore size-z))
      (values center (float size-x 1d0) (float size-y 1d0)))))

(defun carrier-edge-pose (carrier-type surface-link x y)
  "The pose in the map at which a carrier of CARRIER-TYPE (a tray) stands on
the surface link SURFACE-LINK (\"kitchen_island_surface\") near the point X
Y, at the surface's edge nearest that point: its grasped end out over the
edge by `*carrier-edge-clearance*', so that the finger under its rim is off
the surface, and the grasp facing out, where the robot stands."
  (multiple-value-bind (center size-x size-y) (surface-box-frame surface-link)
    (let* ((grasp (cram-xform.robot:find-grasp carrier-type
                                               (first (cram-xform.robot:object-type-grasps carrier-type))))
           (reach (abs (cl-tf:dot-product (cram-xform.robot:grasp-position grasp)
                                          (cram-xform.robot:grasp-approach grasp))))
           (inset (- reach *carrier-edge-clearance*))
           (frame (cl-tf:pose->transform center))
           (local (cl-tf:transform-point (cl-tf:transform-inv frame) (cl-tf:make-3d-vector x y 0)))
           (half-x (* 0.5d0 size-x))
           (half-y (* 0.5d0 size-y))
           ;; The edges, as (distance-from-the-point outward-normal-x outward-normal-y).
           (edges (list (list (- half-x (cl-tf:x local)) 1d0 0d0)
                        (list (+ half-x (cl-tf:x local)) -1d0 0d0)
                        (list (- half-y (cl-tf:y local)) 0d0 1d0)
                        (list (+ half-y (cl-tf:y local)) 0d0 -1d0)))
           (edge (first (sort edges #'< :key #'first))))
      (destructuring-bind (distance normal-x normal-y) edge
        (declare (ignore distance))
        (multiple-value-bind (minimum maximum) (cram-xform.robot:object-type-bounds carrier-type)
          (let* ((half-width (max (abs (second minimum)) (abs (second maximum))))
                 (u (if (zerop normal-x)
                        (max (- half-width half-x) (min (- half-x half-width) (cl-tf:x local)))
                        (* normal-x (- half-x inset))))
                 (v (if (zerop normal-y)
                        (max (- half-width half-y) (min (- half-y half-width) (cl-tf:y local)))
                        (* normal-y (- half-y inset))))
                 (position (cl-tf:transform-point frame (cl-tf:make-3d-vector u v 0)))
                 ;; The carrier's +x, its grasp's approach, points inwards.
                 (inward (cl-tf:rotate (cl-tf:orientation center)
                                       (cl-tf:make-3d-vector (- normal-x) (- normal-y) 0)))
                 (yaw (atan (cl-tf:y inward) (cl-tf:x inward)))
                 (height (+ (cram-xform.robot:surface-top-height surface-link)
                            (cram-xform.robot:object-type-bottom-height carrier-type))))
            (cl-tf:make-pose-stamped desig:*map-frame* (cpl:projection-time)
                                     (cl-tf:make-3d-vector (cl-tf:x position) (cl-tf:y position) height)
                                     (cl-tf:euler->quaternion :az yaw))))))))

;;; A rule or plan that knows where objects should go, as poses, but not
;;; which table that is, asks for (a location (carrier-edge-near ?pose) (for
;;; ?carrier)): resolved in the world of the run, it is the edge nearest the
;;; pose of the surface (of desig:*surface-types*) whose edge is nearest.

(defun world-surface-links ()
  "The surface links of desig:*surface-types* that the current world has."
  (remove-if-not (lambda (link)
                   (handler-case (desig:find-surface link)
                     (desig:designator-error () nil)))
                 (remove-duplicates (loop for (nil . links) in desig:*surface-types* append links)
                                    :test #'string=)))

(defun carrier-edge-near (carrier-type pose)
  "The pose at which a carrier of CARRIER-TYPE goes down at the edge nearest
POSE of the surface under it (the surface whose edge is nearest, see
`carrier-edge-pose'), or NIL when the current world has no surface."
  (let ((x (cl-tf:x (cl-tf:origin pose)))
        (y (cl-tf:y (cl-tf:origin pose)))
        (best nil)
        (best-distance nil))
    (dolist (link (world-surface-links) best)
      (let* ((edge (carrier-edge-pose carrier-type link x y))
             (distance (sqrt (+ (expt (- (cl-tf:x (cl-tf:origin edge)) x) 2)
                                (expt (- (cl-tf:y (cl-tf:origin edge)) y) 2)))))
        (when (or (null best-distance) (< distance best-distance))
          (setf best edge
                best-distance distance))))))

(defun carrier-edge-location-generator (designator)
  "The solution of (a location (carrier-edge-near ?pose) (for ?carrier)):
where the carrier ?CARRIER (an object designator; by default one of the first
of cram-xform.robot:*carrier-types*) goes down at the edge of the surface
under ?POSE, nearest ?POSE."
  (let ((pose (desig:desig-prop-value designator :carrier-edge-near)))
    (when pose
      (let* ((carrier (desig:desig-prop-value designator :for))
             (type (or (and (typep carrier 'desig:object-designator)
                            (desig:desig-prop-value carrier :type))
                       (first cram-xform.robot:*carrier-types*)))
             (edge (carrier-edge-near type pose)))
        (and edge (list edge))))))

(desig:register-location-generator 'carrier-edge-location-generator 'carrier-edge-location-generator
                                   :priority 15 :properties '(:carrier-edge-near :for)
                                   :documentation "(carrier-edge-near ?pose) (for ?carrier): where
the carrier goes down at the edge of the surface under ?pose, nearest ?pose.")
