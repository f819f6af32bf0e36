;;;; Tests of src/robot/perception.lisp: detecting objects by rendering the camera's view.

(in-package #:cram-xform.robot.tests)

(def-suite perception :in robot :description "The perception process module.")

(in-suite perception)

(defparameter *cup-on-the-counter* '(1.4d0 0.3d0)
  "Where on the sink counter the perception tests' cup stands.")

(defun cup-pose ()
  "The pose of the perception tests' cup."
  (apply #'counter-pose :cup *cup-on-the-counter*))

(test a-visible-cup-resolves-the-designator-with-its-pose-and-the-time
  (with-projection (world :robot-pose (base-pose 0.6d0 0.3d0))
    (robot:spawn-object :cup-1 :cup (cup-pose))
    (robot:spawn-object :milk-1 :milk (counter-pose :milk 1.4d0 0.7d0))
    (look-at (cup-pose))
    (let* ((?cup (desig:an object (type cup)))
           (cup ?cup)
           (resolved (exe:perform (desig:a motion (type detecting) (object ?cup))))
           (data (desig:reference resolved)))
      (is (desig:desig-equal cup resolved))
      (is (eq resolved (desig:current-desig cup)))
      (is (eq :cup-1 (desig:object-identifier data)))
      (is (eq :cup (desig:object-type data)))
      (is (eq :cup-1 (desig:desig-prop-value resolved :name)))
      (is (equal "map" (cl-tf:frame-id (desig:object-pose data))))
      (is (cl-tf:pose= (cup-pose) (desig:object-pose data) 1d-6 1d-6))
      ;; Stamped when perception was done: after the looking and the detecting.
      (is (plusp (desig:timestamp resolved)))
      (is (= (desig:timestamp resolved) (cpl:projection-time)))
      (is (= (desig:timestamp resolved) (cl-tf:stamp (desig:object-pose data))))
      (is (cl-tf:pose= (cup-pose) (desig:object-pose-at cup (cpl:projection-time)) 1d-6 1d-6))
      (is (equal '(:cup-1) (robot:motion-record-property
                           (first (robot:task-tree-motion-records (current-tree) :type :detecting))
                           :detected))))))

(test an-occluded-cup-is-not-found
  (with-projection (world :robot-pose (base-pose 0.6d0 0.3d0))
    (robot:spawn-object :cup-1 :cup (cup-pose))
    ;; The cereal box stands between the camera and the cup.
    (robot:spawn-object :cereal :breakfast-cereal (counter-pose :breakfast-cereal 1.3d0 0.3d0)
                        :color '(0.9d0 0.6d0 0.1d0 1d0))
    (look-at (cup-pose))
    (let* ((?cup (desig:an object (type cup)))
           (cup ?cup))
      (let ((failure (handler-case (exe:perform (desig:a motion (type detecting) (object ?cup)))
                       (common-fail:object-not-found (failure) failure))))
        (is (typep failure 'common-fail:object-not-found))
        (is (eq cup (common-fail:object-not-found-object failure))))
      (is (not (desig:effective (desig:current-desig cup))))
      ;; The box itself is seen.
      (is (eq :cereal (desig:object-identifier (desig:reference (detect :breakfast-cereal))))))))

(test what-is-behind-the-camera-is-not-seen
  (with-projection (world :robot-pose (base-pose 0.6d0 0.3d0 pi))
    (robot:spawn-object :cup-1 :cup (cup-pose))
    (look-at (cl-tf:make-pose (cl-tf:make-3d-vector -1d0 0.3d0 0.9d0) (cl-tf:make-identity-rotation)))
    (signals common-fail:object-not-found (detect :cup))))

(test a-named-designator-finds-only-that-object-and-all-finds-every-one
  (with-projection (world :robot-pose (base-pose 0.6d0 0.3d0))
    (robot:spawn-object :cup-1 :cup (cup-pose))
    (robot:spawn-object :cup-2 :cup (counter-pose :cup 1.4d0 0.1d0))
    (look-at (cup-pose))
    ;; The one nearer the image centre comes first.
    (is (eq :cup-1 (desig:object-identifier (desig:reference (detect :cup)))))
    (let ((?name :cup-2))
      (is (eq :cup-2 (desig:object-identifier
                      (desig:reference (exe:perform (desig:a motion (type detecting)
                                                              (object (desig:an object (name ?name))))))))))
    (let ((all (exe:perform (desig:a motion (type detecting) (object (desig:all objects (type cup)))))))
      (is (equal '(:cup-1 :cup-2) (mapcar (lambda (designator)
                                          (desig:object-identifier (desig:reference designator)))
                                        all))))))

(defun detection-outcomes (seed count)
  "Whether each of COUNT detections of a visible cup with a miss chance of a
half succeeded, in a projected run seeded with SEED."
  (let ((robot:*perception-miss-probability* 0.5d0))
    (with-projection (world :robot-pose (base-pose 0.6d0 0.3d0) :seed seed)
      (robot:spawn-object :cup-1 :cup (cup-pose))
      (look-at (cup-pose))
      (loop repeat count
            collect (handler-case (and (detect :cup) t)
                      (common-fail:object-not-found () nil))))))

(test the-same-seed-misses-the-same-objects
  (let ((outcomes (detection-outcomes 7 24)))
    (is (equal outcomes (detection-outcomes 7 24)))
    (is (some #'identity outcomes))
    (is (notevery #'identity outcomes))
    (is (not (equal outcomes (detection-outcomes 8 24))))))

(defparameter *tray-on-the-counter* '(1.45d0 0.3d0)
  "Where on the sink counter the perception tests' tray stands, turned by pi/2.")

(defun tray-pose ()
  "The pose of the perception tests' tray."
  (destructuring-bind (x y) *tray-on-the-counter*
    (robot:standing-pose :tray (robot:surface-top-height robot:*sink-counter-top*) x y :yaw (/ pi 2))))

(defun load-tray (tray types)
  "Stand objects of TYPES in the places 0, 1, ... of the world object TRAY,
attached to it as the grippers process module attaches what is put on a tray."
  (loop for type in types
        for index from 0
        for object = (robot:spawn-object (intern (format nil "~a-ON-TRAY-~d" type index) :keyword) type
                                         (robot:object-relative->map (btr:pose tray)
                                                                     (robot:tray-slot-pose index type)))
        do (btr:attach-object tray object)))

(defun tray-fraction-seen (world)
  "The fraction of the tray's pixels the robot's perception camera sees in WORLD, everything drawn."
  (btr:object-visibility-percentage
   (btr:calculate-object-visibility world (robot:perception-camera (robot:projected-robot)) :tray-1)))

(test a-tray-is-found-under-what-it-carries
  ;; Seen from along its row of places, three boxes on the tray hide most of it.
  (with-projection (world :robot-pose (base-pose 0.27d0 1.02d0 -0.8d0))
    (let ((tray (robot:spawn-object :tray-1 :tray (tray-pose))))
      (load-tray tray '(:breakfast-cereal :breakfast-cereal :breakfast-cereal))
      (look-at (tray-pose))
      ;; Drawn with its load, too little of the tray shows for perception
      ;; (this is how perception missed a loaded tray standing in view).
      (is (< (tray-fraction-seen world) robot:*perception-visibility-threshold*))
      (is (eq :tray-1 (desig:object-identifier (desig:reference (detect :tray)))))
      ;; The load is drawn again afterwards: it still hides the tray from
      ;; other renderings, and is seen itself.
      (is (< (tray-fraction-seen world) robot:*perception-visibility-threshold*))
      (is (member (desig:object-identifier (desig:reference (detect :breakfast-cereal)))
                  '(:breakfast-cereal-on-tray-0 :breakfast-cereal-on-tray-1
                    :breakfast-cereal-on-tray-2))))))
