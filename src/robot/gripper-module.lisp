;;;; The grippers process module: opening (letting go), closing and gripping, and what is between the fingers.

(in-package #:cram-xform.robot)

;;; Closing a gripper on an object between its fingers makes the gripper hold
;;; it (an attachment to the tool frame) with the fingers at the object's
;;; width.  An object is between the fingers when the tool is at one of its
;;; type's grasps (the grasp says the width), or when the finger pads reach
;;; into its box and it is narrow enough across the fingers; closing on nothing closes the fingers, which for a gripping motion
;;; is the failure gripper-closed-completely.  Opening a gripper lets go of
;;; what it holds: the object must then stand still when simulated (else
;;; object-unstable), and if it stands on a carrier (a tray) it is attached
;;; to the carrier, so that it travels with it.

(def-process-module grippers (move-gripper)
  "Carries out opening-gripper, closing-gripper and gripping motions.")

(defparameter *carrier-types* '(:tray)
  "The object types that carry what is put on them: an object let go standing
on one (on the top of its collision geometry) is attached to it.")

(defparameter *finger-pad-reach* '(-0.012d0 0.028d0)
  "Where the finger pads reach along the tool frame's x, behind and beyond it (m).")

(defparameter *placement-settling-time* 0.5d0
  "The seconds of simulation a let-go object must stand still through.")

(defun object-box (object)
  "The box around OBJECT, as three values: the transform from its box's frame
to the map, and the box's minimum and maximum corners (lists x y z) in that
frame.  Typed objects use their type's bounds in their own frame, others the
axis-aligned box of their bodies in the map."
  (let ((type (btr:item-type object)))
    (if (member type *object-types*)
        (multiple-value-bind (minimum maximum) (object-type-bounds type)
          (values (cl-tf:pose->transform (btr:pose object)) minimum maximum))
        (let ((boxes (map 'list #'ffi:body-aabb (btr:object-bodies object))))
          (values (cl-tf:make-identity-transform)
                  (loop for axis below 3 collect (reduce #'min boxes :key (lambda (box) (aref box axis))))
                  (loop for axis below 3
                        collect (reduce #'max boxes :key (lambda (box) (aref box (+ 3 axis))))))))))

(defun object-width-along (object direction)
  "The extent of OBJECT's box along DIRECTION (a unit 3d-vector in the map)."
  (multiple-value-bind (frame minimum maximum) (object-box object)
    (let ((local (cl-tf:rotate (cl-tf:q-inv (cl-tf:rotation frame)) direction)))
      (loop for low in minimum
            for high in maximum
            for component in (list (cl-tf:x local) (cl-tf:y local) (cl-tf:z local))
            sum (* (abs component) (- high low))))))

(defparameter *grasp-position-tolerance* 0.02d0
  "How far (m) the tool frame may be from a grasp's tool pose to hold an object by that grasp.")

(defparameter *grasp-angle-tolerance* 0.35d0
  "How far (rad) the tool's approach and closing axes may turn from a grasp's
to hold an object by that grasp.")

(defun matching-grasp (object tool)
  "The name of the grasp of OBJECT's type whose tool pose, on OBJECT where it
is, the tool pose TOOL (in the map) is at, or NIL: at the grasp's position,
approaching along its approach, the fingers across its closing direction
either way round."
  (let ((type (btr:item-type object)))
    (when (member type *object-types*)
      (let* ((in-object (cl-tf:transform-pose (cl-tf:transform-inv (cl-tf:pose->transform (btr:pose object)))
                                              tool))
             (approach (cl-tf:rotate (cl-tf:orientation in-object) (cl-tf:make-3d-vector 1 0 0)))
             (across (cl-tf:rotate (cl-tf:orientation in-object) (cl-tf:make-3d-vector 0 1 0))))
        (loop for name in (object-type-grasps type)
              for grasp = (find-grasp type name)
              when (and (<= (cl-tf:v-dist (cl-tf:origin in-object) (grasp-position grasp))
                            *grasp-position-tolerance*)
                        (>= (cl-tf:dot-product approach (grasp-approach grasp)) (cos *grasp-angle-tolerance*))
                        (>= (abs (cl-tf:dot-product across (grasp-closing grasp))) (cos *grasp-angle-tolerance*)))
                return name)))))

(defun pads-in-box-p (object tool)
  "True when part of the finger pads' reach along the tool pose TOOL lies in OBJECT's box."
  (multiple-value-bind (frame minimum maximum) (object-box object)
    (let ((to-box (cl-tf:transform* (cl-tf:transform-inv frame) (cl-tf:pose->transform tool))))
      (destructuring-bind (behind beyond) *finger-pad-reach*
        (loop for step from 0 to 4
              for reach = (+ behind (* step (/ (- beyond behind) 4)))
              for point = (cl-tf:transform-point to-box (cl-tf:make-3d-vector reach 0 0))
                thereis (every (lambda (value low high) (<= low value high))
                               (list (cl-tf:x point) (cl-tf:y point) (cl-tf:z point))
                               minimum maximum))))))

(defun holding-opening (robot arm object)
  "The opening of ROBOT's ARM gripper closed on OBJECT between its fingers, or
NIL when OBJECT is not between them: the opening of the grasp of OBJECT's type
the tool is at, else, when the finger pads reach into OBJECT's box and it is
no wider across the fingers than the gripper is open, that width."
  (let* ((tool (tool-frame-pose robot arm))
         (grasp (matching-grasp object tool)))
    (if grasp
        (grasp-gripper-opening (btr:item-type object) grasp)
        (let ((width (object-width-along object (cl-tf:rotate (cl-tf:orientation tool)
                                                              (cl-tf:make-3d-vector 0 1 0)))))
          (and (<= width (+ (btr:joint-state robot (gripper-joint arm)) 1d-3))
               (pads-in-box-p object tool)
               width)))))

(defun held-objects (robot)
  "What ROBOT's grippers hold, as an alist (arm . object) of the arms that hold something."
  (loop for arm in *arms*
        for object = (gripper-object robot arm)
        when object collect (cons arm object)))

(defun object-between-fingers (robot arm &optional preferred)
  "The item between the fingers of ROBOT's ARM gripper, PREFERRED (an item) if
it is one of them; NIL when there is none.  Objects another gripper holds do
not count."
  (let* ((held (mapcar #'cdr (held-objects robot)))
         (candidates (remove-if-not (lambda (object)
                                      (and (typep object 'btr:item) (not (member object held))
                                           (holding-opening robot arm object)))
                                    (btr:objects (btr:world robot)))))
    (if (member preferred candidates) preferred (first candidates))))

(defparameter *support-tolerance* 0.01d0
  "How far (m) an object's bottom may be from a carrier's surface under it for
the object to stand on the carrier.")

(defun object-footprint (object)
  "Where OBJECT stands, as three values in the map: the x and y of the centre
of its box and the height of its box's lowest corner."
  (multiple-value-bind (frame minimum maximum) (object-box object)
    (let ((centre (cl-tf:transform-point frame (apply #'cl-tf:make-3d-vector
                                                      (mapcar (lambda (low high) (/ (+ low high) 2))
                                                              minimum maximum)))))
      (values (cl-tf:x centre) (cl-tf:y centre)
              (loop for x in (list (first minimum) (first maximum))
                    minimize (loop for y in (list (second minimum) (second maximum))
                                   minimize (loop for z in (list (third minimum) (third maximum))
                                                  minimize (cl-tf:z (cl-tf:transform-point
                                                                     frame (cl-tf:make-3d-vector x y z))))))))))

(defun stands-on-p (object support)
  "True when OBJECT stands on SUPPORT, an item of one of `*object-types*': the
centre of OBJECT's footprint is over SUPPORT's collision geometry and OBJECT's
bottom is within `*support-tolerance*' of the top of that geometry there.
Origins say nothing about it: a flat object on a tray has its origin level
with the tray's."
  (let ((type (find-if (lambda (type) (member type *object-types*)) (btr:item-types support))))
    (and type
         (multiple-value-bind (x y bottom) (object-footprint object)
           (let* ((local (cl-tf:transform-point (cl-tf:transform-inv (cl-tf:pose->transform (btr:pose support)))
                                                (cl-tf:make-3d-vector x y bottom)))
                  (surface (object-type-surface-height type (cl-tf:x local) (cl-tf:y local))))
             (and surface (<= (abs (- (cl-tf:z local) surface)) *support-tolerance*)))))))

(defun support-carrier (object)
  "The carrier (an item of `*carrier-types*') OBJECT touches and stands on, or NIL."
  (find-if (lambda (other)
             (and (typep other 'btr:item)
                  (intersection (btr:item-types other) *carrier-types*)
                  (stands-on-p object other)))
           (btr:find-objects-in-contact (btr:world object) object :margin 0.005d0)))

(defun let-go (robot arm)
  "Open ROBOT's ARM gripper and let go of what it holds.  Returns the object
let go of, or NIL, and as a second value whether it stands still."
  (let ((object (release-object robot arm)))
    (if (null object)
        (values nil t)
        (let ((carrier (support-carrier object))
              (stable (btr:stable-p (btr:world robot) object :seconds *placement-settling-time*)))
          (when (and stable carrier)
            (btr:attach-object carrier object))
          (values object stable)))))

(defun grip (robot arm preferred)
  "Close ROBOT's ARM gripper on the object between its fingers (PREFERRED
first) and hold it; close it completely when there is none.  Returns the
object held, or NIL."
  (let ((held (gripper-object robot arm)))
    (if held
        held
        (let ((object (object-between-fingers robot arm preferred)))
          (cond (object
                 (set-gripper-opening robot arm (min *gripper-open-position*
                                                     (holding-opening robot arm object)))
                 (hold-object robot arm object))
                (t (close-gripper robot arm) nil))))))

(defun gripper-arms (arms)
  "ARMS, a motion's gripper property (:left, :right or a list of them), as a list of arms."
  (let ((arms (if (listp arms) arms (list arms))))
    (unless (and arms (every (lambda (arm) (member arm *arms*)) arms))
      (cpl:fail 'common-fail:designator-error
                :designator (motion-context-designator (current-motion))
                :description (format nil "The gripper ~s is none of the PR2's, ~{~s~^ and ~}" arms *arms*)))
    arms))

(defun preferred-object (object)
  "The world item OBJECT (an object designator or a name) names, or NIL."
  (let ((name (if (typep object 'desig:object-designator)
                  (desig:object-designator-name object)
                  object)))
    (and name (btr:object (btr:world (projected-robot)) name))))

(defun held-names (robot)
  "What ROBOT's grippers hold, as an alist (arm . object name)."
  (mapcar (lambda (entry) (cons (car entry) (btr:name (cdr entry)))) (held-objects robot)))

(defun gripper-width (action width)
  "WIDTH, the opening a gripper motion of ACTION asks for (NIL: none), checked:
only opening takes one, between closed and fully open."
  (when width
    (unless (and (eq action :open) (realp width)
                 (<= *gripper-closed-position* width *gripper-open-position*))
      (cpl:fail 'common-fail:designator-error
                :designator (motion-context-designator (current-motion))
                :description (if (eq action :open)
                                 (format nil "A gripper opens to between ~,3f and ~,3f m, not ~s"
                                         *gripper-closed-position* *gripper-open-position* width)
                                 (format nil "Only opening a gripper takes a (position ~s)" width))))
    (coerce width 'double-float)))

(defun move-gripper (action arms object &optional width)
  "Carry out ACTION (:open, :close or :grip) with the projected robot's
grippers ARMS (:left, :right or both), both at once.  :open lets go of what
they hold (object-unstable when it does not stand still) and opens them
fully, or to WIDTH metres between the finger tips; :close closes them,
holding what is between the fingers (OBJECT, a designator or name, preferred);
:grip does the same but fails with gripper-closed-completely when a gripper
closes on nothing.  Returns the objects held, as an alist (arm . object)."
  (let ((robot (projected-robot))
        (arms (gripper-arms arms))
        (preferred (preferred-object object))
        (width (gripper-width action width)))
    (ecase action
      (:open
       (let ((unstable (loop for arm in arms
                             for (released stable) = (multiple-value-list (let-go robot arm))
                             when (and released (not stable)) collect released
                             do (when width
                                  (set-gripper-opening robot arm width)))))
         (motion-done (gripper-motion-duration) :arms arms :held (held-names robot)
                                                :position (or width *gripper-open-position*))
         (when unstable
           (cpl:fail 'common-fail:object-unstable
                     :object (btr:name (first unstable))
                     :description (format nil "~{~a~^ and ~} did not stand still when let go"
                                          (mapcar #'btr:name unstable))))))
      ((:close :grip)
       (let ((empty (loop for arm in arms unless (grip robot arm preferred) collect arm)))
         (when (and empty (eq action :grip))
           (motion-failed 'common-fail:gripper-closed-completely
                          :duration (gripper-motion-duration)
                          :properties (list :arms arms :held (held-names robot))
                          :object object
                          :description (format nil "The ~{~(~a~)~^ and ~} gripper~p closed on nothing"
                                               empty (length empty))))
         (motion-done (gripper-motion-duration) :arms arms :held (held-names robot)))))
    (held-objects robot)))
