;;;; Tests of src/world/objects.lisp: adding objects of each type, their poses, items, removing.

(in-package #:cram-xform.world.tests)

(def-suite objects :in world
  :description "Objects of a world.")

(in-suite objects)

(test primitives-are-added-where-they-are-asked-to-be
  (btr:with-new-world (world)
    (dolist (object (list (btr:add-object world :box :box (at 1 2 3 0.5d0) :size '(0.1 0.2 0.3))
                          (btr:add-object world :sphere :ball (at 1 2 3 0.5d0) :radius 0.1)
                          (btr:add-object world :cylinder :can (at 1 2 3 0.5d0)
                                          :radius 0.05 :height 0.2)))
      (is (cl-tf:pose= (at 1 2 3 0.5d0) (btr:pose object) 1d-12 1d-9)))
    (is (equal '(:box) (btr:item-types (btr:object world :box))))))

(test items-have-their-types-and-mass
  (btr:with-new-world (world)
    (let ((cup (btr:add-object world :cylinder :cup-1 (at 0 0 1) :mass 0.2 :types '(:cup))))
      (is (typep cup 'btr:item))
      (is (eq :cup (btr:item-type cup)))
      (is (near-p 0.2 (btr:object-mass cup))))))

(test setting-a-pose-moves-the-object
  (btr:with-new-world (world)
    (btr:add-object world :box :box (at 0 0 1))
    (setf (btr:pose (btr:object world :box)) '((2 0 1) (0 0 0 1)))
    (is (near-p 2 (cl-tf:x (cl-tf:origin (btr:object-pose :box)))))
    (setf (btr:pose :box) (at 3 0 1))
    (is (near-p 3 (cl-tf:x (cl-tf:origin (btr:object-pose :box)))))))

(test bounding-boxes-cover-all-bodies
  (btr:with-new-world (world)
    (multiple-value-bind (lower upper)
        (btr:aabb (btr:add-object world :box :box (at 1 2 3) :size '(0.2d0 0.4d0 0.6d0)))
      (is (cl-tf:v= (cl-tf:make-3d-vector 0.9d0 1.8d0 2.7d0) lower 1d-9))
      (is (cl-tf:v= (cl-tf:make-3d-vector 1.1d0 2.2d0 3.3d0) upper 1d-9)))))

(test meshes-are-items-of-their-file
  (btr:with-new-world (world)
    (cram-xform.tests:with-temporary-directory (directory)
      (let* ((file (write-box-stl (merge-pathnames "tray.stl" directory) 0.4 0.3 0.02))
             (tray (btr:add-object world :mesh :tray (at 0 0 0.5) :mesh file :mass 0.5
                                                                  :types '(:tray))))
        (add-floor world)
        (btr:simulate world 1)
        (is (eq :tray (btr:item-type tray)))
        (is (near-p 0 (z-of tray) 3d-3))))))

(test a-name-is-taken-once
  (btr:with-new-world (world)
    (btr:add-object world :box :box (at 0 0 1))
    (let ((condition (handler-case (btr:add-object world :sphere :box (at 0 0 1))
                       (btr:object-exists-error (error) error))))
      (is (eq :box (btr:object-exists-error-name condition))))))

(test unknown-object-types-are-refused
  (btr:with-new-world (world)
    (signals btr:world-error (btr:add-object world :teapot :pot (at 0 0 1)))))

(test a-missing-mesh-file-is-named-when-adding
  (btr:with-new-world (world)
    (let ((condition (handler-case (btr:add-object world :mesh :cup (at 0 0 1)
                                                   :mesh "/nonexistent/cup.stl")
                       (btr:mesh-file-error (error) error))))
      (is (string= "/nonexistent/cup.stl" (btr:mesh-file-error-path condition)))
      (is (null (btr:object world :cup))))))

(test removed-objects-are-gone
  (btr:with-new-world (world)
    (let ((box (btr:add-object world :box :box (at 0 0 1))))
      (btr:remove-object world :box)
      (is (null (btr:object world :box)))
      (is (null (btr:objects world)))
      (is (null (btr:world box)))
      (signals btr:unknown-object-error (btr:remove-object world :box)))))
