;;;; The thesis' scenarios 1 to 3 (section 3.1.1): their top-level plans, initial worlds and goals.

(in-package #:cram-xform.scenarios)

;;; Scenario 1: spoon, breakfast-cereal, milk and cup on the sink counter go
;;; to the kitchen island (also with 3 items: cereal, milk, cup; and with 2:
;;; cereal, milk); a tray stands on its base at the counter's fridge end,
;;; which the plan leaves be and the tray-rule uses (thesis Figures 3.8 and
;;; 3.9, and its chapter 4, which evaluates scenario 1 with the tray-rule).  Scenario 2: milk and cup on the fridge's middle shelf and
;;; breakfast-cereal on its bottom shelf, the fridge closed, go to the
;;; island.  Scenario 3: breakfast-cereal and spoon on the sink counter, milk
;;; and cup in the fridge, a tray on its base on the sink counter; all four
;;; objects go to the island, the counter's first.  Each object has its own
;;; place on the island, along the edge the robot reaches from the corridor,
;;; turned so that its front faces away from the robot.

(defparameter *sink-counter-location* '("CounterTop" "iai_kitchen_sink_area_counter_top")
  "The (on ...) type and the (name ...) link of the sink counter, where scenario 1's objects are.")

(defparameter *robot-start-pose*
  (cl-tf:make-pose (cl-tf:make-3d-vector 0.2d0 0.5d0 0d0) (cl-tf:make-identity-rotation))
  "Where the robot starts: in the corridor between the sink counter and the island.")

(defparameter *island-targets*
  '((:spoon -0.9d0 1.3d0) (:breakfast-cereal -0.9d0 1.55d0) (:milk -0.9d0 1.8d0)
    (:cup -0.9d0 2.05d0))
  "Each object type's place on the kitchen island, as (type x y).")

(defparameter *counter-places*
  '((:spoon 1.4d0 0.15d0) (:breakfast-cereal 1.5d0 0.4d0) (:milk 1.45d0 0.65d0)
    (:cup 1.4d0 0.9d0))
  "Where scenario 1's objects stand on the sink counter, as (type x y).")

(defparameter *fridge-places*
  '((:milk 1.42d0 -0.92d0 "iai_fridge_middle_shelf")
    (:cup 1.42d0 -1.15d0 "iai_fridge_middle_shelf")
    (:breakfast-cereal 1.42d0 -0.95d0 "iai_fridge_bottom_shelf"))
  "Where objects stand in the fridge, as (type x y shelf-link).")

(defparameter *scenario-3-counter-places*
  '((:breakfast-cereal 1.5d0 0.6d0) (:spoon 1.42d0 0.9d0))
  "Where scenario 3's counter objects stand on the sink counter, as (type x y).")

(defparameter *scenario-1-tray-place* '(1.45d0 -0.2d0)
  "Where scenario 1's tray stands on its base on the sink counter, as (x y),
turned as scenario 3's: at the counter's fridge end, its rim 0.11 m short of
the spoon, so that it blocks none of the items, with 2, 3 or 4.")

(defparameter *scenario-3-tray-place* '(1.45d0 0.2d0)
  "Where scenario 3's tray stands on its base on the sink counter, as (x y);
it is turned by pi/2, so that its three places lie along the counter's
edge and its rim grasp is taken from the side.")

(defun object-name (type)
  "The world name of a scenario's object of TYPE: its type with -1."
  (intern (format nil "~a-1" (symbol-name type)) :keyword))

(defun surface-pose (type surface-height x y &optional (yaw 0d0))
  "The pose-stamped in the map of an object of TYPE standing at X Y on a
surface whose top is at SURFACE-HEIGHT, turned by YAW."
  (let ((pose (cram-xform.robot:standing-pose type surface-height x y :yaw yaw)))
    (cl-tf:make-pose-stamped desig:*map-frame* 0d0 (cl-tf:origin pose) (cl-tf:orientation pose))))

(defun island-target (type)
  "The pose on the kitchen island where the object of TYPE must end up."
  (destructuring-bind (x y) (rest (or (assoc type *island-targets*)
                                      (error "There is no place on the island for ~s." type)))
    (surface-pose type (cram-xform.robot:surface-top-height cram-xform.robot:*kitchen-island-surface*)
                  x y pi)))

(defun shelf-height (shelf)
  "The height of the top of the fridge shelf link SHELF."
  (cram-xform.robot:surface-top-height shelf))

;;; The top-level plans, written as the thesis writes them.

(cpl:def-top-level-cram-function scenario-1 (transports)
  "Scenario 1: transport each of TRANSPORTS, a list of (object-type
target-pose), from the sink counter to its target."
  (dolist (transport transports)
    (destructuring-bind (?object-type ?target) transport
      (exe:perform (desig:an action
                             (type transporting)
                             (object (desig:an object (type ?object-type)))
                             (location (desig:a location
                                                (on "CounterTop")
                                                (name "iai_kitchen_sink_area_counter_top")))
                             (target (desig:a location (pose ?target))))))))

(cpl:def-top-level-cram-function scenario-2 (transports)
  "Scenario 2: transport each of TRANSPORTS, a list of (object-type
shelf-link target-pose), from the shelf of the closed fridge to its target."
  (dolist (transport transports)
    (destructuring-bind (?object-type ?shelf ?target) transport
      (exe:perform (desig:an action
                             (type transporting-from-container)
                             (object (desig:an object (type ?object-type)))
                             (location (desig:a location (on "FridgeShelf") (name ?shelf)))
                             (container (desig:an object (type fridge)))
                             (target (desig:a location (pose ?target))))))))

(cpl:def-top-level-cram-function scenario-3 (counter-transports fridge-transports)
  "Scenario 3: transport each of COUNTER-TRANSPORTS, (object-type
target-pose), from the sink counter, then each of FRIDGE-TRANSPORTS,
(object-type shelf-link target-pose), from the fridge, to its target."
  (dolist (transport counter-transports)
    (destructuring-bind (?object-type ?target) transport
      (exe:perform (desig:an action
                             (type transporting)
                             (object (desig:an object (type ?object-type)))
                             (location (desig:a location
                                                (on "CounterTop")
                                                (name "iai_kitchen_sink_area_counter_top")))
                             (target (desig:a location (pose ?target)))))))
  (dolist (transport fridge-transports)
    (destructuring-bind (?object-type ?shelf ?target) transport
      (exe:perform (desig:an action
                             (type transporting-from-container)
                             (object (desig:an object (type ?object-type)))
                             (location (desig:a location (on "FridgeShelf") (name ?shelf)))
                             (container (desig:an object (type fridge)))
                             (target (desig:a location (pose ?target))))))))

;;; The scenarios.

(defun counter-objects (places)
  "The scenario objects standing on the sink counter at PLACES, (type x y)."
  (let ((height (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*)))
    (mapcar (lambda (place)
              (destructuring-bind (type x y) place
                (make-scenario-object (object-name type) type
                                      (cram-xform.robot:standing-pose type height x y))))
            places)))

(defun fridge-objects (types)
  "The scenario objects of TYPES standing in the fridge at `*fridge-places*'."
  (mapcar (lambda (type)
            (destructuring-bind (x y shelf) (rest (assoc type *fridge-places*))
              (make-scenario-object (object-name type) type
                                    (cram-xform.robot:standing-pose type (shelf-height shelf) x y))))
          types))

(defun island-goals (types)
  "The goals of the objects of TYPES: their places on the island."
  (mapcar (lambda (type) (make-goal (object-name type) (island-target type))) types))

(defun scenario-1-objects (items)
  "The object types of scenario 1 with ITEMS (2, 3 or 4) items, in the order they are transported."
  (ecase items
    (4 '(:spoon :breakfast-cereal :milk :cup))
    (3 '(:breakfast-cereal :milk :cup))
    (2 '(:breakfast-cereal :milk))))

(defun tray-objects (place)
  "A tray on its base on the sink counter at PLACE, (x y), both turned by pi/2."
  (let ((height (cram-xform.robot:surface-top-height cram-xform.robot:*sink-counter-top*))
        (yaw (/ pi 2)))
    (destructuring-bind (x y) place
      (list (make-scenario-object :tray-base-1 :tray-base
                                  (cram-xform.robot:standing-pose :tray-base height x y :yaw yaw))
            (make-scenario-object :tray-1 :tray
                                  (cram-xform.robot:standing-pose
                                   :tray (+ height (cl-tf:z (cram-xform.robot:object-type-dimensions :tray-base)))
                                   x y :yaw yaw))))))

(defun make-scenario-1 (items)
  "Scenario 1 with ITEMS items, a tray standing by."
  (let ((types (scenario-1-objects items)))
    (make-scenario
     :name (intern (format nil "SCENARIO-1-~d" items) :keyword)
     :description (format nil "Scenario 1: ~{~(~a~)~^, ~} from the sink counter to the kitchen island; a tray on its base on the sink counter" types)
     :plan 'scenario-1
     :arguments (list (mapcar (lambda (type) (list type (island-target type))) types))
     :objects (append (counter-objects (remove-if-not (lambda (place) (member (first place) types))
                                                      *counter-places*))
                      (tray-objects *scenario-1-tray-place*))
     :robot-pose *robot-start-pose*
     :goals (island-goals types))))

(defun make-scenario-2 ()
  "Scenario 2: three objects from the closed fridge to the island."
  (let ((types '(:milk :cup :breakfast-cereal)))
    (make-scenario
     :name :scenario-2
     :description "Scenario 2: milk, cup and breakfast-cereal from the closed fridge to the kitchen island"
     :plan 'scenario-2
     :arguments (list (mapcar (lambda (type)
                                (list type (fourth (assoc type *fridge-places*)) (island-target type)))
                              types))
     :objects (fridge-objects types)
     :robot-pose *robot-start-pose*
     :goals (island-goals types))))

(defun make-scenario-3 ()
  "Scenario 3: two objects from the sink counter and two from the fridge to
the island, a tray standing by on the counter."
  (let ((counter-types '(:breakfast-cereal :spoon))
        (fridge-types '(:milk :cup)))
    (make-scenario
     :name :scenario-3
     :description "Scenario 3: breakfast-cereal and spoon from the sink counter, milk and cup from the closed fridge, to the kitchen island; a tray on its base on the sink counter"
     :plan 'scenario-3
     :arguments (list (mapcar (lambda (type) (list type (island-target type))) counter-types)
                      (mapcar (lambda (type)
                                (list type (fourth (assoc type *fridge-places*)) (island-target type)))
                              fridge-types))
     :objects (append (counter-objects *scenario-3-counter-places*)
                      (fridge-objects fridge-types)
                      (tray-objects *scenario-3-tray-place*))
     :robot-pose *robot-start-pose*
     :goals (island-goals (append counter-types fridge-types)))))

(defun thesis-scenario (number &key (items 4))
  "The thesis' scenario NUMBER (1, 2 or 3; scenario 1 with ITEMS 2, 3 or 4),
registered the first time it is asked for."
  (let ((name (ecase number
                (1 (intern (format nil "SCENARIO-1-~d" items) :keyword))
                (2 :scenario-2)
                (3 :scenario-3))))
    (or (gethash name *scenarios*)
        (register-scenario (ecase number
                             (1 (make-scenario-1 items))
                             (2 (make-scenario-2))
                             (3 (make-scenario-3)))))))

(defmethod find-scenario ((number integer) &key (items 4))
  (thesis-scenario number :items items))
