;;;; Containers (thesis section 3.1.1): what a container designator names, and the accessing-container, closing-container and transporting-from-container plans.

(in-package #:cram-xform.plans)

;;; A container is a door or drawer of an environment (the kitchen), moved
;;; through its joint, as the thesis' plans resolve straight to projection
;;; code: (an object (type fridge)) or (an object (type drawer) (urdf-name
;;; "sink_area_left_upper_drawer_main")), with (part-of :kitchen) when the
;;; environment has another name.  The joint is the parent joint of the
;;; container's link; open is its upper limit and closed its lower one
;;; unless the container type says otherwise.
;;;
;;; The thesis had to allow collisions with an opened container, because its
;;; fridge was a single bounding box.  Our fridge is modelled hollow, with
;;; walls and shelves as separate boxes, so the arms reach inside it with
;;; collisions checked as everywhere else and nothing needs to be allowed.

(defparameter *container-retries* 6
  "How many other base poses accessing or closing a container tries when the
robot cannot stand at one or would collide with the moving door or drawer.")

(defparameter *handle-approach-distance* 0.1d0
  "How far (m) in front of a container's handle, out along the handle link's
-x (which points out of the kitchen's doors and drawers), the point is that
the robot's arm must reach to move the container.")

(defparameter *container-types*
  '((:fridge :link "iai_fridge_door" :handle-link "iai_fridge_door_handle")
    (:drawer))
  "What the plans know of each container type, as (type . plist): its :link
(the moving link; else the designator's urdf-name), its :handle-link (where
the robot goes to move it; else the moving link), and :open-position and
:closed-position when they are not the joint's limits.")

(defstruct (container (:constructor make-container
                          (environment link joint handle-link open-position closed-position)))
  "A door or drawer of the environment object ENVIRONMENT (its name): its
moving LINK, the JOINT that moves it, the HANDLE-LINK the robot goes to, and
the joint positions OPEN-POSITION and CLOSED-POSITION."
  (environment nil)
  (link "" :type string)
  (joint "" :type string)
  (handle-link "" :type string)
  (open-position 0d0 :type double-float)
  (closed-position 0d0 :type double-float))

(setf (documentation 'container-p 'function) "True for a `container'."
      (documentation 'container-environment 'function)
      "The name of the environment object the container is part of."
      (documentation 'container-link 'function) "The container's moving link (door or drawer)."
      (documentation 'container-joint 'function) "The joint that opens and closes the container."
      (documentation 'container-handle-link 'function) "The link the robot goes to in order to move the container."
      (documentation 'container-open-position 'function) "The container joint's position when open."
      (documentation 'container-closed-position 'function) "The container joint's position when closed.")

(defun container-error (designator control &rest arguments)
  "Signal a designator error about the container DESIGNATOR."
  (cpl:fail 'common-fail:designator-error
            :designator designator
            :description (apply #'format nil control arguments)))

(defun find-container (designator &optional (world btr:*current-bullet-world*))
  "The `container' the object DESIGNATOR (a container description) names in WORLD."
  (let* ((type (desig:desig-prop-value designator :type))
         (specification (or (assoc type *container-types*)
                            (container-error designator "~s is no container type; they are ~{~(~s~)~^, ~}"
                                             type (mapcar #'car *container-types*))))
         (environment-name (or (desig:desig-prop-value designator :part-of)
                               cram-xform.robot:*kitchen-name*))
         (environment (or (btr:object world environment-name)
                          (container-error designator "The world has no environment ~s" environment-name)))
         (link-name (or (desig:desig-prop-value designator :urdf-name)
                        (getf (rest specification) :link)
                        (container-error designator "A ~(~a~) container needs its (urdf-name ...)" type)))
         (link (or (ffi:find-urdf-link (btr:urdf environment) link-name)
                   (container-error designator "~s has no link ~s" environment-name link-name)))
         (joint-index (ffi:urdf-link-parent-joint link))
         (joint (and joint-index (aref (ffi:urdf-description-joints (btr:urdf environment)) joint-index))))
    (unless (and joint (member (ffi:urdf-joint-type joint) '(:revolute :prismatic)))
      (container-error designator "The link ~s of ~s does not move on a revolute or prismatic joint"
                       link-name environment-name))
    (multiple-value-bind (lower upper) (btr:joint-limits environment (ffi:urdf-joint-name joint))
      (make-container environment-name link-name (ffi:urdf-joint-name joint)
                      (or (getf (rest specification) :handle-link) link-name)
                      (float (or (getf (rest specification) :open-position) upper) 1d0)
                      (float (or (getf (rest specification) :closed-position) lower) 1d0)))))

(defun container-position (container)
  "The position of CONTAINER's joint now."
  (btr:joint-state (btr:find-object (container-environment container)) (container-joint container)))

(defun container-open-p (container)
  "True when CONTAINER's joint is away from its closed position."
  (> (abs (- (container-position container) (container-closed-position container))) 1d-3))

(defun handle-approach-pose (container)
  "The pose in the map `*handle-approach-distance*' in front of CONTAINER's
handle, where the robot's hand goes to move it."
  (let ((handle (btr:link-pose (btr:find-object (container-environment container))
                               (container-handle-link container))))
    (pose-in-map (cl-tf:transform-pose (cl-tf:pose->transform handle)
                                       (cl-tf:make-pose (cl-tf:make-3d-vector
                                                         (- *handle-approach-distance*) 0 0)
                                                        (cl-tf:make-identity-rotation))))))

(defun container-clearance-validator (designator pose)
  "Reject the base POSE of a location DESIGNATOR with (clear-of-container
?container) at which the robot would collide with the container's moving
part at its open position (a fridge door swinging open into the corridor)."
  (let ((container-designator (desig:desig-prop-value designator :clear-of-container))
        (robot (and btr:*current-bullet-world*
                    (btr:object btr:*current-bullet-world* desig:*robot-name*))))
    (if (not (and container-designator robot))
        :unknown
        (let* ((container (find-container container-designator))
               (environment (btr:find-object (container-environment container)))
               (joint (container-joint container))
               (old-joint (btr:joint-state environment joint))
               (old-pose (btr:pose robot)))
          (unwind-protect
               (progn
                 (setf (btr:joint-state environment joint) (container-open-position container)
                       (btr:pose robot) (cl-tf:make-pose (cl-tf:origin pose) (cl-tf:orientation pose)))
                 (if (find-if (lambda (collision)
                                (and (eq (second collision) environment)
                                     (equal (third collision) (container-link container))))
                              (btr:robot-collisions robot))
                     :reject
                     :unknown))
            (setf (btr:pose robot) old-pose
                  (btr:joint-state environment joint) old-joint))))))

(desig:register-location-validator 'container-clearance-validator 'container-clearance-validator
                                   :priority 55 :properties '(:clear-of-container)
                                   :documentation "(clear-of-container ?container): rejects base poses
at which the robot would collide with the container's door or drawer when open.")

(defun move-container (?container position failure-type)
  "Navigate to a base pose from which an arm reaches in front of the
container ?CONTAINER (a designator)'s handle, clear of its open door or
drawer, and move its joint to POSITION; when the robot cannot stand at a
base pose or would collide there with the moving part, try the next one, up
to `*container-retries*' times; then fail with FAILURE-TYPE."
  (let* ((container (find-container ?container))
         (?environment (container-environment container))
         (?joint (container-joint container))
         (?position position)
         (?handle-pose (handle-approach-pose container))
         (?reach-location (desig:a location (reachable-for pr2)
                                   (location (desig:a location (pose ?handle-pose)))
                                   (clear-of-container ?container))))
    (cpl:with-retry-counters ((base-pose-retries *container-retries*))
      (cpl:with-failure-handling
          (((or common-fail:manipulation-failure common-fail:navigation-failure) (failure)
            (cpl:do-retry base-pose-retries
              (let ((next (next-location-solution ?reach-location)))
                (when next
                  (setf ?reach-location next)
                  (cpl:retry))))
            (cpl:fail failure-type
                      :object ?container
                      :description (format nil "Moving ~a of ~a to ~,3f failed at every base pose it tried (last: ~a)"
                                           ?joint ?environment ?position
                                           (common-fail:error-description failure)))))
        (exe:perform (desig:an action (type navigating) (location ?reach-location)))
        (exe:perform (desig:a motion (type moving-environment-joint)
                              (object ?environment) (joint ?joint) (joint-angle ?position)))))
    ?container))

(defun access-container (?container)
  "Open the container ?CONTAINER (a container designator): navigate to it and
move its door or drawer to the open position (nothing to do when it is
open already).  Fails with environment-manipulation-impossible when no base
pose lets the robot open it."
  (let ((container (find-container ?container)))
    (if (container-open-p container)
        ?container
        (move-container ?container (container-open-position container)
                        'common-fail:environment-manipulation-impossible))))

(defun close-container (?container)
  "Close the container ?CONTAINER (a container designator): navigate to it
and move its door or drawer to the closed position (nothing to do when it is
closed already).  Fails with environment-manipulation-impossible when no
base pose lets the robot close it."
  (let ((container (find-container ?container)))
    (if (container-open-p container)
        (move-container ?container (container-closed-position container)
                        'common-fail:environment-manipulation-impossible)
        ?container)))

(defun transport-from-container (?object ?location ?target ?container ?arm)
  "Transport the object ?OBJECT from the location ?LOCATION inside the
container ?CONTAINER to the location ?TARGET (thesis Figure 3.5): perform
accessing-container, fetching, closing-container and delivering, in that
order.  Returns ?OBJECT."
  (exe:perform (desig:an action (type accessing-container) (container ?container)))
  (exe:perform (desig:an action (type fetching)
                         (object ?object) (location ?location)
                         (when ?arm (arm ?arm))))
  (exe:perform (desig:an action (type closing-container) (container ?container)))
  (exe:perform (desig:an action (type delivering)
                         (object ?object) (target ?target)
                         (when ?arm (arm ?arm))))
  ?object)
