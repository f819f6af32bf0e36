;;;; Tests of src/world/world-state.lisp: a restored state returns every pose, joint and attachment exactly.

(in-package #:cram-xform.world.tests)

(def-suite world-state :in world
  :description "Saving and restoring worlds.")

(in-suite world-state)

(defun add-pile (world)
  "A floor, a pile of three loose boxes and a tray with a cup in WORLD."
  (add-floor world)
  (loop for i below 3
        do (btr:add-object world :box (intern (format nil "BOX-~d" i) :keyword)
                           (at (* 0.03 i) 0 (+ 0.1 (* 0.25 i)) (* 0.2 i))
                           :size '(0.2 0.2 0.2) :mass 1))
  (let ((tray (btr:add-object world :box :tray (at 1 0 0.5) :size '(0.4 0.3 0.02) :mass 1)))
    (btr:attach-object tray (btr:add-object world :box :cup (at 1 0 0.56) :size '(0.05 0.05 0.1)
                                                                           :mass 0.1))))

(defun all-poses (world)
  "Every object's pose in WORLD, as an alist by name."
  (mapcar (lambda (object) (cons (btr:name object) (btr:pose object))) (btr:objects world)))

(test a-restored-state-returns-every-pose-exactly
  (btr:with-new-world (world)
    (add-pile world)
    (btr:simulate world 0.2)
    (let* ((state (btr:world-state world))
           (poses (all-poses world)))
      (btr:simulate world 1)
      (setf (btr:pose :tray) (at 3 3 1))
      (is (not (equalp poses (all-poses world))))
      (btr:restore-world-state state)
      (is (equalp poses (all-poses world))))))

(test runs-from-a-restored-state-are-the-same
  (btr:with-new-world (world)
    (add-pile world)
    (let ((state (btr:world-state world)))
      (flet ((run-from-state ()
               (btr:restore-world-state state)
               (btr:simulate world 1)
               (all-poses world)))
        (let ((first-run (run-from-state)))
          (is (equalp first-run (run-from-state)))
          (is (equalp first-run (run-from-state))))))))

(test objects-added-since-go-and-objects-removed-since-come-back
  (btr:with-new-world (world)
    (add-pile world)
    (let ((state (btr:world-state world))
          (poses (all-poses world)))
      (btr:remove-object world :box-1)
      (btr:remove-object world :tray)
      (btr:add-object world :sphere :ball (at 5 5 5))
      (btr:restore-world-state state)
      (is (null (btr:object world :ball)))
      (is (equalp poses (all-poses world)))
      (is (btr:object-attached :tray :cup))
      (setf (btr:pose :tray) (at 2 0 0.5))
      (is (near-p 2 (x-of (btr:object world :cup)))))))

(test a-state-restores-again-after-an-object-came-back
  ;; The object put back has new bodies; the next restore must use them.
  (btr:with-new-world (world)
    (add-pile world)
    (let ((state (btr:world-state world))
          (poses (all-poses world)))
      (btr:remove-object world :box-1)
      (btr:restore-world-state state)
      (setf (btr:pose :box-1) (at 4 4 4))
      (btr:restore-world-state state)
      (is (equalp poses (all-poses world))))))

(test attachments-and-joints-come-back
  (btr:with-new-world (world)
    (let* ((arm (add-test-arm world))
           (cup (btr:add-object world :box :cup (at 1.43 0 0.6) :size '(0.05 0.05 0.05) :mass 0.1))
           (state (progn (setf (btr:joint-state arm "shoulder") 0.3) (btr:world-state world)))
           (cup-pose (btr:pose cup))
           (hand-pose (btr:link-pose arm "hand")))
      (btr:attach-object arm cup :link "hand")
      (setf (btr:joint-state arm "shoulder") 1.2
            (btr:pose arm) (at 0 0 0))
      (btr:restore-world-state state)
      (is (near-p 0.3 (btr:joint-state arm "shoulder") 0))
      (is (equalp hand-pose (btr:link-pose arm "hand")))
      (is (equalp cup-pose (btr:pose cup)))
      (is (null (btr:object-attached arm cup)))
      (btr:simulate world 0.3)
      (is (< (z-of cup) 0.5)))))

(test with-stored-world-puts-the-world-back
  (btr:with-new-world (world)
    (add-pile world)
    (let ((poses (all-poses world)))
      (btr:with-stored-world (world)
        (btr:simulate world 1))
      (is (equalp poses (all-poses world))))))
