;;;; Tests of src/world/contacts.lisp: contact predicates and robot collisions with allowed pairs.

(in-package #:cram-xform.world.tests)

(def-suite contacts :in world
  :description "Contacts and collisions of objects.")

(in-suite contacts)

(defmacro with-table-scene ((world) &body body)
  "Run BODY in a new WORLD with a floor, a :table, a :cup resting on it and a
:ball floating beside it."
  `(btr:with-new-world (,world)
     (add-floor ,world)
     (btr:add-object ,world :box :table (at 0 0 0.4) :size '(0.8 0.8 0.8))
     (btr:add-object ,world :box :cup (at -0.3d0 0 0.85d0) :size '(0.06 0.06 0.1) :mass 0.1)
     (btr:add-object ,world :sphere :ball (at 2 0 1) :radius 0.1)
     (btr:simulate ,world 0.5)
     ,@body))

(test contacts-are-found-and-not-found
  (with-table-scene (world)
    (is (btr:contact-p world :cup :table))
    (is (btr:contact-p world :table :floor))
    (is (not (btr:contact-p world :cup :ball)))
    (is (not (btr:contact-p world :cup :floor)))
    (is (btr:contact-p world :cup :ball :margin 3))
    (signals btr:unknown-object-error (btr:contact-p world :cup :saucer))))

(test objects-in-contact-are-listed
  (with-table-scene (world)
    (is (equal '(:table) (mapcar #'btr:name (btr:find-objects-in-contact world :cup))))
    (is (null (btr:find-objects-in-contact world :ball)))
    (is (null (set-exclusive-or '((:table :floor) (:cup :table))
                                (mapcar (lambda (pair) (mapcar #'btr:name pair))
                                        (btr:find-all-contacts world))
                                :test (lambda (a b) (null (set-exclusive-or a b))))))))

(test robot-collisions-leave-out-allowed-pairs-and-attached-objects
  (with-table-scene (world)
    ;; The small box under the arm's hand dips 5 mm into the cup's top; the
    ;; rest of the arm clears the cup and the table.
    (let ((arm (add-test-arm world :pose (at -0.73d0 0 0.385d0))))
      (is (equal '(("hand" :cup nil))
                 (mapcar (lambda (collision)
                           (list (first collision) (btr:name (second collision)) (third collision)))
                         (btr:robot-collisions arm))))
      (is (equal '(:cup) (mapcar #'btr:name (btr:robot-colliding-objects-without-attached arm))))
      (is (null (btr:robot-collisions arm :allowed-collisions '(("hand" :cup t)))))
      (is (null (btr:robot-collisions arm :allowed-collisions '((t :cup)))))
      (btr:attach-object arm :cup :link "hand")
      (is (null (btr:robot-colliding-objects-without-attached arm)))
      (is (btr:robot-collisions arm)))))
