;;;; Tests of src/world/attachments.lisp: attached objects follow their parents until detached.

(in-package #:cram-xform.world.tests)

(def-suite attachments :in world
  :description "Objects following objects and links.")

(in-suite attachments)

(defun x-of (object)
  "The x coordinate of OBJECT's origin."
  (cl-tf:x (cl-tf:origin (btr:pose object))))

(test a-cup-on-a-tray-moves-with-the-tray
  (btr:with-new-world (world)
    (let ((tray (btr:add-object world :box :tray (at 0 0 1) :size '(0.4 0.3 0.02) :mass 1))
          (cup (btr:add-object world :cylinder :cup (at 0.1d0 0 1.06d0) :radius 0.03 :height 0.1
                                                                         :mass 0.1)))
      (btr:attach-object tray cup)
      (is (eq t (btr:object-attached :tray :cup)))
      (is (equal '(:cup) (btr:attached-objects tray)))
      (setf (btr:pose tray) (at 2 1 0.8d0 (/ pi 2)))
      ;; The cup's offset (0.1 0 0.06) turns with the tray.
      (is (cl-tf:pose= (at 2 1.1d0 0.86d0 (/ pi 2)) (btr:pose cup) 1d-9 1d-9)))))

(test attached-objects-chain-and-do-not-fall
  (btr:with-new-world (world)
    (let ((holder (btr:add-object world :box :holder (at 0 0 1) :size '(0.1 0.1 0.1)))
          (tray (btr:add-object world :box :tray (at 0 0 0.9) :size '(0.4 0.3 0.02) :mass 1))
          (cup (btr:add-object world :box :cup (at 0 0 0.96) :size '(0.05 0.05 0.1) :mass 0.1)))
      (btr:attach-object holder tray)
      (btr:attach-object tray cup)
      (btr:simulate world 0.5)
      (is (near-p 0.96 (z-of cup) 1d-9))
      (setf (btr:pose holder) (at 1 0 1))
      (is (near-p 1 (x-of cup) 1d-9))
      (is (btr:detach-object holder tray))
      (btr:simulate world 0.3)
      (is (< (z-of tray) 0.8))
      (is (< (z-of cup) 0.86)))))

(test a-detached-object-stays-where-it-is
  (btr:with-new-world (world)
    (let ((tray (btr:add-object world :box :tray (at 0 0 1) :size '(0.4 0.3 0.02)))
          (cup (btr:add-object world :box :cup (at 0 0 1.06) :size '(0.05 0.05 0.1))))
      (btr:attach-object tray cup)
      (btr:detach-object tray cup)
      (is (not (btr:object-attached tray cup)))
      (is (null (btr:detach-object tray cup)))
      (setf (btr:pose tray) (at 1 0 1))
      (is (near-p 0 (x-of cup))))))

(test setting-an-attached-objects-pose-moves-its-attachment
  (btr:with-new-world (world)
    (let ((tray (btr:add-object world :box :tray (at 0 0 1) :size '(0.4 0.3 0.02)))
          (cup (btr:add-object world :box :cup (at 0 0 1.06) :size '(0.05 0.05 0.1))))
      (btr:attach-object tray cup)
      (setf (btr:pose cup) (at 0.1 0 1.06))
      (setf (btr:pose tray) (at 1 0 1))
      (is (near-p 1.1 (x-of cup))))))

(test an-object-cannot-follow-itself
  (btr:with-new-world (world)
    (let ((a (btr:add-object world :box :a (at 0 0 1)))
          (b (btr:add-object world :box :b (at 1 0 1))))
      (btr:attach-object a b)
      (signals btr:attachment-error (btr:attach-object b a))
      (signals btr:attachment-error (btr:attach-object a a))
      (signals btr:unknown-link-error (btr:attach-object a b :link "hand")))))

(test removing-a-parent-frees-its-objects
  (btr:with-new-world (world)
    (let ((tray (btr:add-object world :box :tray (at 0 0 1) :size '(0.4 0.3 0.02)))
          (cup (btr:add-object world :box :cup (at 0 0 1.06) :size '(0.05 0.05 0.1) :mass 0.1)))
      (btr:attach-object tray cup)
      (btr:remove-object world tray)
      (is (null (btr:object-attachment cup)))
      (btr:simulate world 0.3)
      (is (< (z-of cup) 1)))))
