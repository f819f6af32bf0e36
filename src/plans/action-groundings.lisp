;;;; The action designators the plans perform, and their groundings (desig:action-grounding facts) to the plan functions.

(in-package #:cram-xform.plans)

;;; The action types and their properties ([...] optional):
;;;
;;;   navigating       (location ?location)                      navigate
;;;   looking          (target ?location) | (pose ?pose) | (object ?object)
;;;                    | (frame "link") | (direction forward)     look
;;;   detecting        (object ?object)                          detect
;;;   searching        (object ?object) (location ?location)     search-for-object
;;;   parking-arms     [(arms (:left :right))]                   park-arms
;;;   picking-up       (object ?object) (arm ?arm) (grasp ?grasp)  pick-up
;;;                    [(configurations ?configurations)]
;;;   placing          (object ?object) (target ?location) [(arm ?arm)]  place
;;;   fetching         (object ?object) (location ?location) [(arm ?arm)] [(grasp ?grasp)]
;;;                                                              fetch
;;;   delivering       (object ?object) (target ?location) [(arm ?arm)]  deliver
;;;   transporting     (object ?object) (location ?location) (target ?location) [(arm ?arm)]
;;;                                                              transport
;;;   accessing-container  (container ?container)                access-container
;;;   closing-container    (container ?container)                close-container
;;;   transporting-from-container  (object ?object) (location ?location)
;;;                    (target ?location) (container ?container) [(arm ?arm)]
;;;                                                              transport-from-container
;;;
;;; ?object is an object designator, ?location a location designator, ?arm
;;; :left or :right, ?grasp a grasp of the object's type (:front, :top ...),
;;; ?container a container designator (see containers.lisp), ?configurations
;;; the joint states a check found for the pre-grasp, grasp and lift (see
;;; feasible-grasp).

(prolog:def-fact-group pick-and-place-actions (desig:action-grounding)

  (prolog:<- (desig:action-grounding ?designator (navigate ?location))
    (desig:desig-prop ?designator (:type :navigating))
    (desig:desig-prop ?designator (:location ?location)))

  (prolog:<- (desig:action-grounding ?designator (look ?kind ?target))
    (desig:desig-prop ?designator (:type :looking))
    (member ?kind (:target :pose :object :frame :direction))
    (desig:desig-prop ?designator (?kind ?target)))

  (prolog:<- (desig:action-grounding ?designator (detect ?object))
    (desig:desig-prop ?designator (:type :detecting))
    (desig:desig-prop ?designator (:object ?object)))

  (prolog:<- (desig:action-grounding ?designator (search-for-object ?object ?location))
    (desig:desig-prop ?designator (:type :searching))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:location ?location)))

  (prolog:<- (desig:action-grounding ?designator (park-arms ?arms))
    (desig:desig-prop ?designator (:type :parking-arms))
    (once (or (desig:desig-prop ?designator (:arms ?arms))
              (equal ?arms nil))))

  (prolog:<- (desig:action-grounding ?designator (pick-up ?object ?arm ?grasp ?configurations))
    (desig:desig-prop ?designator (:type :picking-up))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:arm ?arm))
    (desig:desig-prop ?designator (:grasp ?grasp))
    (once (or (desig:desig-prop ?designator (:configurations ?configurations))
              (equal ?configurations nil))))

  (prolog:<- (desig:action-grounding ?designator (place ?object ?target ?arm))
    (desig:desig-prop ?designator (:type :placing))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:target ?target))
    (once (or (desig:desig-prop ?designator (:arm ?arm))
              (equal ?arm nil))))

  (prolog:<- (desig:action-grounding ?designator (fetch ?object ?location ?arm ?grasp))
    (desig:desig-prop ?designator (:type :fetching))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:location ?location))
    (once (or (desig:desig-prop ?designator (:arm ?arm))
              (equal ?arm nil)))
    (once (or (desig:desig-prop ?designator (:grasp ?grasp))
              (equal ?grasp nil))))

  (prolog:<- (desig:action-grounding ?designator (deliver ?object ?target ?arm))
    (desig:desig-prop ?designator (:type :delivering))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:target ?target))
    (once (or (desig:desig-prop ?designator (:arm ?arm))
              (equal ?arm nil))))

  (prolog:<- (desig:action-grounding ?designator (transport ?object ?location ?target ?arm))
    (desig:desig-prop ?designator (:type :transporting))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:location ?location))
    (desig:desig-prop ?designator (:target ?target))
    (once (or (desig:desig-prop ?designator (:arm ?arm))
              (equal ?arm nil))))

  (prolog:<- (desig:action-grounding ?designator (access-container ?container))
    (desig:desig-prop ?designator (:type :accessing-container))
    (desig:desig-prop ?designator (:container ?container)))

  (prolog:<- (desig:action-grounding ?designator (close-container ?container))
    (desig:desig-prop ?designator (:type :closing-container))
    (desig:desig-prop ?designator (:container ?container)))

  (prolog:<- (desig:action-grounding ?designator
                                     (transport-from-container ?object ?location ?target
                                                               ?container ?arm))
    (desig:desig-prop ?designator (:type :transporting-from-container))
    (desig:desig-prop ?designator (:object ?object))
    (desig:desig-prop ?designator (:location ?location))
    (desig:desig-prop ?designator (:target ?target))
    (desig:desig-prop ?designator (:container ?container))
    (once (or (desig:desig-prop ?designator (:arm ?arm))
              (equal ?arm nil)))))
