;;;; Tests of src/world/visibility.lisp: objects behind walls are not visible, in front of them they are.

(in-package #:cram-xform.world.tests)

(def-suite visibility :in world
  :description "Visibility by rendering.")

(in-suite visibility)

(defmacro with-wall-scene ((world camera) &body body)
  "Run BODY in a new WORLD with a :wall 3 m in front of CAMERA (at the origin,
1 m up, looking along x) and a :cup on a floor."
  `(btr:with-new-world (,world)
     (add-floor ,world)
     (btr:add-object ,world :box :wall (at 3 0 1) :size '(0.1 3 2))
     (btr:add-object ,world :box :cup (at 4 0 1) :size '(0.1 0.1 0.2))
     (let ((,camera (make-instance 'btr:camera :pose (at 0 0 1))))
       ,@body)))

(test an-object-behind-a-wall-is-not-visible
  (with-wall-scene (world camera)
    (let ((visibility (btr:calculate-object-visibility world camera :cup)))
      (is (= 0 (btr:object-visibility-percentage visibility)))
      (is (equal '(:wall) (mapcar #'btr:name (btr:object-visibility-occluding-objects visibility)))))
    (is (not (btr:object-visible-p world camera :cup)))
    (is (equal '(:wall) (mapcar #'btr:name (btr:occluding-objects world camera :cup))))))

(test an-object-in-front-of-a-wall-is-visible
  (with-wall-scene (world camera)
    (setf (btr:pose :cup) (at 2 0 1))
    (is (= 1 (btr:object-visibility-percentage (btr:calculate-object-visibility world camera :cup))))
    (is (btr:object-visible-p world camera :cup))
    (is (null (btr:occluding-objects world camera :cup)))))

(test a-half-hidden-object-is-half-visible
  (with-wall-scene (world camera)
    (btr:add-object world :box :screen (at 1.5 0.25 1) :size '(0.05 0.5 1))
    (setf (btr:pose :cup) (at 2 0 1))
    (let ((visibility (btr:calculate-object-visibility world camera :cup)))
      (is (< 0.2 (btr:object-visibility-percentage visibility) 0.8))
      (is (equal '(:screen) (mapcar #'btr:name (btr:object-visibility-occluding-objects visibility)))))))

(test an-object-beside-the-view-is-not-visible
  (with-wall-scene (world camera)
    (setf (btr:pose :cup) (at 0 2 1))
    (is (= 0 (btr:object-visibility-percentage (btr:calculate-object-visibility world camera :cup))))))
