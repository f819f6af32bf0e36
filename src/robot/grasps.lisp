;;;; Grasping knowledge per object type: tool frame poses relative to the object, pre-grasp and lift.

(in-package #:cram-xform.robot)

;;; The PR2's tool frame points its x out of the gripper (the direction it
;;; approaches in), its y across the fingers (the direction they open in) and
;;; its z = x cross y.  A grasp says, in the object's frame, where the tool
;;; frame goes, the direction it approaches from and the one the fingers close
;;; along, and how far apart the fingers are when they hold the object.

(defparameter *pre-grasp-distance* 0.10d0
  "How far short of the grasp, back along the approach, the gripper is opened.")

(defparameter *lift-distance* 0.10d0
  "How far up a grasped object is lifted before the robot moves.")

(defstruct (grasp (:constructor %make-grasp))
  "How the PR2 grasps an object of one type."
  (object-type nil :type keyword)
  (name nil :type keyword)
  (position nil :type cl-tf:3d-vector)
  (approach nil :type cl-tf:3d-vector)
  (closing nil :type cl-tf:3d-vector)
  (holding-opening 0d0 :type double-float))

(setf (documentation 'grasp-p 'function) "True for a `grasp'."
      (documentation 'grasp-object-type 'function) "The object type the grasp is for."
      (documentation 'grasp-name 'function)
      "The grasp's name: :front, :back, :top or :rim."
      (documentation 'grasp-position 'function)
      "Where the tool frame goes, in the object's frame."
      (documentation 'grasp-approach 'function)
      "The unit direction, in the object's frame, the gripper moves in to grasp."
      (documentation 'grasp-closing 'function)
      "The unit direction, in the object's frame, across the fingers."
      (documentation 'grasp-holding-opening 'function)
      "The gripper opening (m) when it holds the object: the object's width
between the fingers.")

(defun vector3 (list)
  "The cl-tf 3d-vector of the three numbers in LIST."
  (apply #'cl-tf:make-3d-vector (mapcar (lambda (value) (coerce value 'double-float)) list)))

(defparameter *front* '(1 0 0) "Approaching along the object's +x, from its -x side.")
(defparameter *back* '(-1 0 0) "Approaching along the object's -x, from its +x side.")
(defparameter *down* '(0 0 -1) "Approaching from above.")

(defparameter *grasp-specifications*
  ;; type grasp position approach closing holding-opening
  `((:cup :front (0 0 0.01d0) ,*front* (0 1 0) 0.08d0)
    (:cup :top (0 0 0.03d0) ,*down* (0 1 0) 0.08d0)
    (:milk :front (0 0 0.02d0) ,*front* (0 1 0) 0.06d0)
    (:milk :back (0 0 0.02d0) ,*back* (0 -1 0) 0.06d0)
    (:milk :top (0 0 0.08d0) ,*down* (0 1 0) 0.06d0)
    (:breakfast-cereal :front (-0.045d0 0 0.03d0) ,*front* (0 1 0) 0.07d0)
    (:breakfast-cereal :back (0.045d0 0 0.03d0) ,*back* (0 -1 0) 0.07d0)
    (:breakfast-cereal :top (0 0 0.13d0) ,*down* (0 1 0) 0.07d0)
    (:spoon :top (-0.04d0 0 0.024d0) ,*down* (0 1 0) 0.03d0)
    (:bowl :rim (-0.072d0 0 0.012d0) ,*down* (1 0 0) 0.006d0)
    (:tray :rim (-0.205d0 0 0) ,*front* (0 0 1) 0.03d0))
  "Each object type's grasps: the tool frame's position in the object's frame,
the approach, the closing direction and the holding opening.  The cup's handle
points along its +x, so it is taken from the front (handle behind) or the top.
The positions keep the finger pads (reaching 0.028 m past the tool frame, 0.012 m short of it)
on the object and off the surface it stands on; the tray's rim grasp pinches
the plate and rim from the side, its lower finger in the room the tray base
leaves under the overhanging rim.")

(defparameter *grasps*
  (mapcar (lambda (specification)
            (destructuring-bind (type name position approach closing opening) specification
              (%make-grasp :object-type type :name name :position (vector3 position)
                           :approach (vector3 approach) :closing (vector3 closing)
                           :holding-opening (coerce opening 'double-float))))
          *grasp-specifications*)
  "All grasps, made from `*grasp-specifications*'.")

(defun object-type-grasps (type)
  "The names of the grasps objects of TYPE can be taken with (the tray base: none)."
  (check-object-type type)
  (loop for grasp in *grasps* when (eq type (grasp-object-type grasp)) collect (grasp-name grasp)))

(defparameter *grasp-aliases* '((:side . :front))
  "Other names of grasps: the thesis' side grasp is the front one, taken from
the object's side that faces the robot.")

(defun find-grasp (type name)
  "The `grasp' NAME (or an alias of `*grasp-aliases*') of TYPE; an error names
both when there is none."
  (check-object-type type)
  (or (let ((name (or (cdr (assoc name *grasp-aliases*)) name)))
        (find-if (lambda (grasp) (and (eq type (grasp-object-type grasp)) (eq name (grasp-name grasp))))
                 *grasps*))
      (error "Objects of type ~(~s~) have no grasp ~s; they have ~:[none~;~:*~{~s~^, ~}~]."
             type name (object-type-grasps type))))

(defun grasp-orientation (grasp)
  "The tool frame's orientation in the object's frame for GRASP."
  (let* ((x (grasp-approach grasp))
         (y (grasp-closing grasp))
         (z (cl-tf:cross-product x y))
         (matrix (make-array '(3 3) :element-type 'double-float)))
    (loop for column in (list x y z)
          for j from 0
          do (setf (aref matrix 0 j) (cl-tf:x column)
                   (aref matrix 1 j) (cl-tf:y column)
                   (aref matrix 2 j) (cl-tf:z column)))
    (cl-tf:matrix->quaternion matrix)))

(defun grasp-pose (type name)
  "The pose of the tool frame in the frame of an object of TYPE grasped by NAME."
  (let ((grasp (find-grasp type name)))
    (cl-tf:make-pose (grasp-position grasp) (grasp-orientation grasp))))

(defun pre-grasp-pose (type name &key (distance *pre-grasp-distance*))
  "The tool frame's pose, in the object's frame, DISTANCE short of grasp NAME."
  (let ((grasp (find-grasp type name)))
    (cl-tf:make-pose (cl-tf:v- (grasp-position grasp) (cl-tf:v* (grasp-approach grasp) distance))
                     (grasp-orientation grasp))))

(defun object-relative->map (object-pose pose)
  "POSE, given in the frame of an object at OBJECT-POSE in the map, in the map."
  (cl-tf:transform-pose (cl-tf:pose->transform object-pose) pose))

(defun lifted (pose &optional (distance *lift-distance*))
  "POSE, a pose in the map, DISTANCE higher."
  (cl-tf:make-pose (cl-tf:v+ (cl-tf:origin pose) (cl-tf:make-3d-vector 0 0 distance))
                   (cl-tf:orientation pose)))

(defun grasp-poses (type name object-pose)
  "The tool frame poses in the map for grasping an object of TYPE at
OBJECT-POSE by NAME, in the order the gripper takes them: the pre-grasp pose,
the grasp pose and the lift pose; placing takes them in reverse."
  (let ((grasp (object-relative->map object-pose (grasp-pose type name))))
    (list (object-relative->map object-pose (pre-grasp-pose type name))
          grasp
          (lifted grasp))))

(defun grasp-gripper-opening (type name)
  "The gripper opening that holds an object of TYPE grasped by NAME."
  (grasp-holding-opening (find-grasp type name)))

(defparameter *tray-slots* '(-0.09d0 0.03d0 0.15d0)
  "Where along the tray's x its three places are; the -x end stays free for the rim grasp.")

(defparameter *tray-plate-top* -0.005d0
  "The height of the tray plate's top in the tray's frame.")

(defun tray-slot-pose (index type)
  "The pose, in the tray's frame, of an object of TYPE standing upright in the
tray's place INDEX (0, 1 or 2), turned so that its longer side runs along the tray."
  (unless (and (integerp index) (< -1 index (length *tray-slots*)))
    (error "A tray has the places 0 to ~d, not ~s." (1- (length *tray-slots*)) index))
  (cl-tf:make-pose (cl-tf:make-3d-vector (nth index *tray-slots*) 0d0
                                         (+ *tray-plate-top* (object-type-bottom-height type)))
                   (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) (/ pi 2))))
