;;;; Base poses from costmaps: (reachable-for pr2) and (visible-for pr2) with (location ?loc) or (object ?obj).

(in-package #:cram-xform.designators)

;;; A base pose to reach or see a target is sampled from a costmap around the
;;; target: a Gaussian around it, times a ring at a distance suited to
;;; reaching (the arm's reach) or seeing (the camera's range), times the
;;; kitchen's occupancy: only the floor (the environments' `*floor-links*',
;;; when they have some), and none of it within the robot's footprint radius
;;; of an obstacle.  Each pose stands on the floor and faces the target.  With
;;; both reachable-for and visible-for, both rings apply.

(defparameter *robot-footprint-radius* 0.35d0
  "The radius (m) of the circle around the base's centre the robot's base
covers: the occupancy keeps the base centre this far from obstacles.")

(defparameter *reach-distance-range* '(0.5d0 0.9d0)
  "The planar distances (m) from the base's centre to a target the arms can
reach, as (minimum maximum).")

(defparameter *visibility-distance-range* '(0.7d0 2.0d0)
  "The planar distances (m) from the base's centre to a target the head
camera sees well, as (minimum maximum).")

(defparameter *reach-standard-deviation* 0.6d0
  "The standard deviation (m) of the Gaussian around the target of reachable-for.")

(defparameter *visibility-standard-deviation* 1.2d0
  "The standard deviation (m) of the Gaussian around the target of visible-for.")

(defparameter *costmap-resolution* 0.05d0
  "The edge length (m) of the cells of base pose costmaps.")

(defun base-pose-designator-p (designator)
  "True when the location DESIGNATOR describes a base pose of the robot."
  (or (find-property designator :reachable-for) (find-property designator :visible-for)))

(defun costmap-target (designator)
  "The pose of the target of the base pose DESIGNATOR: its (location ...) or
(object ...); a `designator-error' when it has neither or the target has no pose."
  (let* ((location (desig-prop-value designator :location))
         (object (desig-prop-value designator :object))
         (value (or location object)))
    (unless value
      (error 'designator-error
             :designator designator
             :description "A reachable-for or visible-for location needs a (location ...) or an (object ...) to reach or see"))
    (or (target-pose value)
        (error 'designator-error
               :designator designator
               :description (format nil "The target ~a has no known pose" value)))))

(defun base-pose-costmap (designator target)
  "The costmap of the base poses the location DESIGNATOR describes around the
cl-tf pose TARGET, over the current world's floor."
  (let* ((x (cl-tf:x (cl-tf:origin target)))
         (y (cl-tf:y (cl-tf:origin target)))
         (rings (append (and (find-property designator :reachable-for)
                             (list (cons *reach-distance-range* *reach-standard-deviation*)))
                        (and (find-property designator :visible-for)
                             (list (cons *visibility-distance-range*
                                         *visibility-standard-deviation*)))))
         (outer (reduce #'max rings :key #'cadar))
         (costmap (make-costmap x y (+ outer *costmap-resolution*)
                                :resolution *costmap-resolution*)))
    (let ((floor (floor-extents)))
      (when floor
        (costmap-multiply costmap (area-cost-function floor))))
    (costmap-multiply costmap (occupancy-cost-function (floor-obstacle-extents)
                                                       *robot-footprint-radius*))
    (loop for ((minimum maximum) . standard-deviation) in rings
          do (costmap-multiply costmap (range-cost-function x y minimum maximum))
             (costmap-multiply costmap (gaussian-cost-function x y standard-deviation)))
    costmap))

(defun pose-facing (x y target)
  "The pose-stamped on the floor at X Y turned about z towards the cl-tf pose TARGET."
  (let ((origin (cl-tf:origin target)))
    (cl-tf:make-pose-stamped *map-frame* (cpl:projection-time)
                             (cl-tf:make-3d-vector x y 0d0)
                             (cl-tf:euler->quaternion
                              :az (atan (- (cl-tf:y origin) y) (- (cl-tf:x origin) x))))))

(defun base-pose-location-generator (designator)
  "The endless lazy list of base poses sampled for (reachable-for ...) and
(visible-for ...) locations, facing their target."
  (when (base-pose-designator-p designator)
    (let ((target (costmap-target designator)))
      (costmap-samples (base-pose-costmap designator target)
                       (lambda (x y) (pose-facing x y target))))))

(register-location-generator 'base-pose-location-generator 'base-pose-location-generator
                             :priority 20 :properties '(:reachable-for :visible-for :location :object)
                             :documentation "(reachable-for robot) or (visible-for robot) with
(location ?loc) or (object ?obj): base poses sampled from a costmap around the target.")
