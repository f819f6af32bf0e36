;;;; Locations on a carrier (a tray): (a location (on-carrier ?tray) (for ?object) [(slot n)]), the free places of the tray for that object.

(in-package #:cram-xform.plans)

;;; A tray has places for upright objects (cram-xform.robot:tray-slot-pose);
;;; the solutions are the poses, in the map, of the places no other object
;;; stands on, in order, for an object of the (for ...) object's type.  The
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
  (let ((center (cl-tf:origin pose))
        (carrier-z (cl-tf:z (cl-tf:origin (btr:pose carrier)))))
    (some (lambda (object)
            (and (typep object 'btr:item)
                 (not (eq object carrier))
                 (not (eq object placed))
                 (let ((origin (cl-tf:origin (btr:pose object))))
                   (and (> (cl-tf:z origin) carrier-z)
                        (< (cl-tf:z origin) (+ carrier-z 0.4d0))
                        (< (sqrt (+ (expt (- (cl-tf:x origin) (cl-tf:x center)) 2)
                                    (expt (- (cl-tf:y origin) (cl-tf:y center)) 2)))
                           *slot-clearance*)))))
          (btr:objects (btr:world carrier)))))

(defun carrier-free-slot-poses (carrier type &key placed slot)
  "The poses-stamped in the map of the places of the world object CARRIER on
which no item other than PLACED stands, for an object of TYPE; only place
SLOT when given."
  (loop for index in (if slot (list slot) (alexandria:iota *carrier-slots*))
        for pose = (pose-in-map (cram-xform.robot:object-relative->map
                                 (btr:pose carrier) (cram-xform.robot:tray-slot-pose index type)))
        unless (slot-taken-p carrier placed pose)
          collect pose))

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
