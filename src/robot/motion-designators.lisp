;;;; The motion designators the projected robot carries out, and their groundings into process module commands.

(in-package #:cram-xform.robot)

;;; The motions, as CRAM's cram-common-designators names them, and the
;;; command each is grounded to (desig:motion-grounding):
;;;
;;;   (a motion (type going) (pose ?pose))                    (move-base ?pose)
;;;     ?pose: the base goal, a pose-stamped in "map" or a frame of the robot
;;;     (a plain pose is in the map).
;;;   (a motion (type moving-torso) (joint-angle ?height))     (move-torso ?height)
;;;   (a motion (type looking) (pose ?pose))                   (move-head :pose ?pose)
;;;   (a motion (type looking) (target ?location-designator))  (move-head :target ...)
;;;   (a motion (type looking) (object ?object-designator))    (move-head :object ...)
;;;   (a motion (type looking) (frame "link-name"))            (move-head :frame ...)
;;;   (a motion (type looking) (direction forward))            (move-head :direction ...)
;;;   (a motion (type detecting) (object ?object-designator))  (detect ?current-designator)
;;;   (a motion (type opening-gripper) (gripper ?arm-or-arms) [(position ?width)])
;;;                                                            (move-gripper :open ...)
;;;     ?width: the opening in metres between the finger tips (by default fully open).
;;;   (a motion (type closing-gripper) (gripper ?arm-or-arms)) (move-gripper :close ...)
;;;   (a motion (type gripping) (gripper ?arm) [(object ?obj)]) (move-gripper :grip ...)
;;;     (arm ?arm) may stand for (gripper ?arm); ?arm-or-arms is :left, :right
;;;     or (:left :right).
;;;   (a motion (type moving-tcp) [(left-pose ?pose)] [(right-pose ?pose)]
;;;             [(collision-mode avoid-all|allow-hand|allow-all)]
;;;             [(collision-object ?object)]
;;;             [(left-configuration ?states)] [(right-configuration ?states)])
;;;                                                            (move-tcp ...)
;;;     ?states: the joint states (an alist with the torso joint) a check
;;;     found reaching the arm's pose; the motion's IK starts from them.
;;;   (a motion (type moving-arm-joints) [(left-joint-states ?states)]
;;;             [(right-joint-states ?states)])                (move-arm-joints ...)
;;;     ?states: an alist (joint-name . value), the seven values from the
;;;     shoulder out, or :park.
;;;   (a motion (type moving-environment-joint) (object ?name) (joint "name")
;;;             (joint-angle ?value))                          (move-environment-joint ...)

(prolog:def-fact-group projected-robot-motions (desig:motion-grounding)

  (prolog:<- (desig:motion-grounding ?designator (move-base ?pose))
    (desig-prop ?designator (:type :going))
    (desig-prop ?designator (:pose ?pose)))

  (prolog:<- (desig:motion-grounding ?designator (move-torso ?height))
    (desig-prop ?designator (:type :moving-torso))
    (desig-prop ?designator (:joint-angle ?height)))

  (prolog:<- (desig:motion-grounding ?designator (move-head ?kind ?target))
    (desig-prop ?designator (:type :looking))
    (member ?kind (:pose :target :object :frame :direction))
    (desig-prop ?designator (?kind ?target)))

  (prolog:<- (desig:motion-grounding ?designator (detect ?current-object))
    (desig-prop ?designator (:type :detecting))
    (desig-prop ?designator (:object ?object))
    (current-designator ?object ?current-object))

  (prolog:<- (desig:motion-grounding ?designator (move-gripper ?action ?arms ?object ?width))
    (desig-prop ?designator (:type ?type))
    (member (?type ?action) ((:opening-gripper :open) (:closing-gripper :close)
                             (:gripping :grip)))
    (once (or (desig-prop ?designator (:gripper ?arms))
              (desig-prop ?designator (:arm ?arms))))
    (once (or (desig-prop ?designator (:object ?object))
              (equal ?object nil)))
    (once (or (desig-prop ?designator (:position ?width))
              (equal ?width nil))))

  (prolog:<- (desig:motion-grounding ?designator (move-tcp ?left-pose ?right-pose
                                                           ?collision-mode ?collision-object
                                                           ?left-configuration ?right-configuration))
    (desig-prop ?designator (:type :moving-tcp))
    (once (or (desig-prop ?designator (:left-pose ?left-pose))
              (equal ?left-pose nil)))
    (once (or (desig-prop ?designator (:right-pose ?right-pose))
              (equal ?right-pose nil)))
    (once (or (desig-prop ?designator (:collision-mode ?collision-mode))
              (equal ?collision-mode :avoid-all)))
    (once (or (desig-prop ?designator (:collision-object ?collision-object))
              (equal ?collision-object nil)))
    (once (or (desig-prop ?designator (:left-configuration ?left-configuration))
              (equal ?left-configuration nil)))
    (once (or (desig-prop ?designator (:right-configuration ?right-configuration))
              (equal ?right-configuration nil))))

  (prolog:<- (desig:motion-grounding ?designator (move-arm-joints ?left-states ?right-states))
    (desig-prop ?designator (:type :moving-arm-joints))
    (once (or (desig-prop ?designator (:left-joint-states ?left-states))
              (equal ?left-states nil)))
    (once (or (desig-prop ?designator (:right-joint-states ?right-states))
              (equal ?right-states nil))))

  (prolog:<- (desig:motion-grounding ?designator (move-environment-joint ?object ?joint ?value))
    (desig-prop ?designator (:type :moving-environment-joint))
    (desig-prop ?designator (:object ?object))
    (desig-prop ?designator (:joint ?joint))
    (desig-prop ?designator (:joint-angle ?value))))

(prolog:def-fact-group projected-robot-process-modules (matching-process-module)

  (prolog:<- (matching-process-module ?designator navigation)
    (desig-prop ?designator (:type :going)))

  (prolog:<- (matching-process-module ?designator torso)
    (desig-prop ?designator (:type :moving-torso)))

  (prolog:<- (matching-process-module ?designator ptu)
    (desig-prop ?designator (:type :looking)))

  (prolog:<- (matching-process-module ?designator perception)
    (desig-prop ?designator (:type :detecting)))

  (prolog:<- (matching-process-module ?designator grippers)
    (desig-prop ?designator (:type ?type))
    (member ?type (:opening-gripper :closing-gripper :gripping)))

  (prolog:<- (matching-process-module ?designator arms)
    (desig-prop ?designator (:type ?type))
    (member ?type (:moving-tcp :moving-arm-joints)))

  (prolog:<- (matching-process-module ?designator environment-manipulation)
    (desig-prop ?designator (:type :moving-environment-joint))))
