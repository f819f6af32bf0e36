;;;; The simplest location generators: (pose ?pose) and (obj ?object), and how a property value names a pose.

(in-package #:cram-xform.designators)

(defparameter *map-frame* "map"
  "The frame the poses location designators generate are given in.")

(defun stamped-pose (pose)
  "POSE (a cl-tf pose) as a pose-stamped in `*map-frame*' stamped with the
projection time; a pose-stamped stays as it is."
  (if (typep pose 'cl-tf:pose-stamped)
      pose
      (cl-tf:make-pose-stamped *map-frame* (cpl:projection-time)
                               (cl-tf:origin pose) (cl-tf:orientation pose))))

(defun world-object-named (name)
  "The object of the current world named NAME, or NIL (also without a world)."
  (and name btr:*current-bullet-world*
       (btr:object btr:*current-bullet-world* name)))

(defun object-designator-world-object (designator)
  "The world object the object DESIGNATOR names (through its reference or
its name property), or NIL."
  (world-object-named (object-designator-name designator)))

(defun target-pose (value)
  "The pose the designator property VALUE stands for: a pose itself; the
reference of a location designator; the pose an object designator references,
else the pose of the world object it names; the pose of the world object
named VALUE.  NIL when VALUE names no pose."
  (typecase value
    (cl-tf:pose value)
    (location-designator (reference value))
    (object-designator
     (let ((effective (newest-effective-designator value)))
       (if (and effective (typep (designator-data effective) 'object-designator-data)
                (object-pose (designator-data effective)))
           (object-pose (designator-data effective))
           (let ((object (object-designator-world-object value)))
             (and object (stamped-pose (btr:pose object)))))))
    (symbol (let ((object (world-object-named value)))
              (and object (stamped-pose (btr:pose object)))))))

(defun pose-location-generator (designator)
  "The solution of (a location (pose ?pose)): ?pose."
  (let ((pose (desig-prop-value designator :pose)))
    (cond ((null pose) nil)
          ((typep pose 'cl-tf:pose) (list pose))
          (t (error 'designator-error
                    :designator designator
                    :description (format nil "The location's pose ~s is not a cl-tf pose" pose))))))

(defun object-location-generator (designator)
  "The solution of (a location (obj ?object)): where the object is, ?object
being an object designator or the name of a world object."
  (let ((object (desig-prop-value designator :obj)))
    (when object
      (let ((pose (target-pose object)))
        (unless pose
          (error 'designator-error
                 :designator designator
                 :description (format nil "The location's object ~a has no known pose (not perceived, not in the world)"
                                      object)))
        (list pose)))))

(register-location-generator 'pose-location-generator 'pose-location-generator
                             :priority 1 :properties '(:pose)
                             :documentation "(pose ?pose): the pose itself.")

(register-location-generator 'object-location-generator 'object-location-generator
                             :priority 2 :properties '(:obj)
                             :documentation "(obj ?object): the object's pose.")
