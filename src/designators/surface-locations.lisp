;;;; Placement poses on surfaces: (on "CounterTop") (name "iai_kitchen_sink_area_counter_top") (for ?object), sampled where no object stands.

(in-package #:cram-xform.designators)

;;; The generator samples points uniformly over the top face of the surface
;;; link's collision box (or of every link of the surface type when there is
;;; no (name ...)), kept far enough from the edges for the (for ...) object to
;;; stand on it.  A solution is where the object's origin goes: on the face,
;;; raised by how far the object reaches below its origin, turned like the
;;; surface.  The free space validator rejects points where the object would
;;; overlap an object already there.

(defparameter *surface-edge-margin* 0.02d0
  "How far (m) placement points stay from a surface's edges, beyond the
placed object's own radius.")

(defparameter *default-placement-radius* 0.04d0
  "The radius (m) of the free space a placement point needs when the
designator names no (for ...) object.")

(defparameter *default-placement-height* 0.1d0
  "The height (m) of the free space a placement point needs when the
designator names no (for ...) object.")

(defun placement-object (designator)
  "The world object the (for ...) property of the location DESIGNATOR names,
or NIL when it has none; a `designator-error' when it names no world object."
  (let ((value (desig-prop-value designator :for)))
    (when value
      (or (typecase value
            (btr:object value)
            (object-designator (object-designator-world-object value))
            (symbol (world-object-named value)))
          (error 'designator-error
                 :designator designator
                 :description (format nil "The object to place, ~a, is not an object of the world" value))))))

(defun placement-footprint (designator)
  "The room the placement DESIGNATOR needs, as three values: the radius, how
far below the pose the object reaches, and the height."
  (let ((object (placement-object designator)))
    (if object
        (object-footprint object)
        (values *default-placement-radius* 0d0 *default-placement-height*))))

(defun designator-surfaces (designator)
  "The surfaces the (on ...) location DESIGNATOR puts things on: its (name
...) link, or every link of the world `*surface-types*' gives its (on ...) type."
  (let ((name (desig-prop-value designator :name))
        (type (desig-prop-value designator :on)))
    (if name
        (list (find-surface name))
        (let* ((world (current-world))
               (surfaces (loop for link in (surface-type-links type)
                               for object = (find-link-object link world)
                               for surface = (and object (ignore-errors (find-surface link world)))
                               when surface collect surface)))
          (or surfaces
              (error 'designator-error
                     :designator designator
                     :description (format nil "The world has no surface of the type ~s (see desig:*surface-types*)"
                                          type)))))))

(defun surface-sampler (surface radius below)
  "A function of no arguments returning a placement pose on SURFACE drawn
from `*random-state*' for an object of RADIUS reaching BELOW under its
origin; NIL when the object does not fit on SURFACE."
  (let* ((box (surface-box surface))
         (half-x (- (* 0.5d0 (world-box-size-x box)) radius *surface-edge-margin*))
         (half-y (- (* 0.5d0 (world-box-size-y box)) radius *surface-edge-margin*))
         (transform (cl-tf:pose->transform (world-box-pose box)))
         (top (* 0.5d0 (world-box-size-z box)))
         (orientation (cl-tf:orientation (world-box-pose box))))
    (when (and (plusp half-x) (plusp half-y))
      (lambda ()
        (let* ((u (- (random (* 2 half-x)) half-x))
               (v (- (random (* 2 half-y)) half-y))
               (point (cl-tf:transform-point transform (cl-tf:make-3d-vector u v top))))
          (cl-tf:make-pose-stamped *map-frame* (cpl:projection-time)
                                   (cl-tf:make-3d-vector (cl-tf:x point) (cl-tf:y point)
                                                         (+ (cl-tf:z point) below))
                                   orientation))))))

(defun surface-location-generator (designator)
  "The endless lazy list of placement poses of an (on ...) location, spread
uniformly over its surfaces' top faces (a surface drawn by its usable area)."
  (when (find-property designator :on)
    (multiple-value-bind (radius below) (placement-footprint designator)
      (let* ((samplers (loop for surface in (designator-surfaces designator)
                             for sampler = (surface-sampler surface radius below)
                             when sampler
                               collect (let ((box (surface-box surface)))
                                         (cons (* (max 0d0 (- (world-box-size-x box) (* 2 radius)))
                                                  (max 0d0 (- (world-box-size-y box) (* 2 radius))))
                                               sampler))))
             (total (reduce #'+ samplers :key #'car)))
        (when (and samplers (plusp total))
          (cut:lazy-list ()
            (let ((choice (random total)))
              (cut:cont (funcall (cdr (or (find-if (lambda (entry) (minusp (decf choice (car entry))))
                                               samplers)
                                      (first (last samplers)))))))))))))

(defun overlapping-object (designator pose)
  "An object of the world that an object placed at POSE for the (on ...)
location DESIGNATOR would overlap, or NIL."
  (multiple-value-bind (radius below height) (placement-footprint designator)
    (let* ((world (current-world))
           (placed (placement-object designator))
           (ignored (append (robot-carried-objects world)
                            (and placed (list placed))
                            (and placed (mapcar (lambda (name) (btr:object world name))
                                                (btr:attached-objects placed)))))
           (origin (cl-tf:origin pose))
           (x (cl-tf:x origin))
           (y (cl-tf:y origin))
           (bottom (- (cl-tf:z origin) below))
           (top (+ bottom height)))
      (find-if (lambda (object)
                 (and (not (typep object 'btr:robot-object))
                      (not (member object ignored))
                      (some (lambda (extent)
                              (destructuring-bind (min-x min-y min-z max-x max-y max-z) extent
                                (and (< min-z top) (> max-z bottom)
                                     (let ((dx (max 0d0 (- min-x x) (- x max-x)))
                                           (dy (max 0d0 (- min-y y) (- y max-y))))
                                       (< (+ (* dx dx) (* dy dy)) (* radius radius))))))
                            (object-extents object))))
               (btr:objects world)))))

(defun surface-free-space-validator (designator pose)
  "Reject placement poses of (on ...) locations where the placed object would
overlap an object already standing there."
  (cond ((not (find-property designator :on)) :unknown)
        ((overlapping-object designator pose) :reject)
        (t :unknown)))

(register-location-generator 'surface-location-generator 'surface-location-generator
                             :priority 10 :properties '(:on :name :for)
                             :documentation "(on type) (name link) (for ?object): placement
poses sampled uniformly over the surface's top face.")

(register-location-validator 'surface-free-space-validator 'surface-free-space-validator
                             :priority 20
                             :documentation "Rejects placement poses where an object stands.")
