;;;; Saving and restoring the whole state of a world cheaply, so that runs restart from one state without reloading anything.

(in-package #:cram-xform.world)

;;; A state holds the bodies' states as bullet-wrapper reads them (restored
;;; bit for bit), each object's attachment and attached objects, and each
;;; URDF object's root pose and joint positions.  Objects added since are
;;; removed on restore and objects removed since are put back, from their
;;; body specs.  Restoring also makes the simulation forget its contact caches,
;;; so a run that starts by restoring a state is the same every time.

(defstruct (object-state (:constructor make-object-state
                             (object bodies attachment attached-objects root-pose joint-positions)))
  "What restoring needs to know of one object."
  object bodies attachment attached-objects root-pose joint-positions)

(defstruct (world-state (:constructor %make-world-state (world objects bodies body-states)))
  "The state of a world's objects, as `world-state' takes it."
  (world nil)
  (objects '() :type list)
  (bodies nil :type ffi:body-handle-array)
  (body-states nil :type ffi:double-array))

(setf (documentation 'world-state-world 'function) "The world the state was taken of.")

(defun all-body-handles (objects)
  "The bodies of OBJECTS, one after the other, as a body handle array."
  (let ((handles (make-array (reduce #'+ objects :key (lambda (object)
                                                        (length (object-bodies object))))
                             :element-type '(unsigned-byte 64)))
        (start 0))
    (dolist (object objects handles)
      (replace handles (object-bodies object) :start1 start)
      (incf start (length (object-bodies object))))))

(defun world-state (&optional (world *current-bullet-world*))
  "The state of WORLD: every object's place, motion, attachments and joints."
  (let* ((objects (objects world))
         (bodies (all-body-handles objects)))
    (%make-world-state
     world
     (mapcar (lambda (object)
               (make-object-state object (object-bodies object)
                                  (and (object-attachment object)
                                       (copy-attachment (object-attachment object)))
                                  (copy-list (attached-objects object))
                                  (and (typep object 'robot-object) (root-pose object))
                                  (and (typep object 'robot-object)
                                       (copy-seq (joint-positions object)))))
             objects)
     bodies
     (ffi:bodies-states bodies))))

(defun put-object-back (world object)
  "Put OBJECT, removed from WORLD since, back into it."
  (check-new-name world (name object))
  (setf (slot-value object 'world) world
        (object-attachment object) nil
        (attached-objects object) '())
  (register-object world object))

(defun restore-world-state (state &optional (world (world-state-world state)))
  "Put WORLD back into STATE, as `world-state' took it of WORLD."
  (unless (eq world (world-state-world state))
    (world-error "A world state can only be restored into the world it was taken of."))
  (let* ((saved (world-state-objects state))
         (saved-objects (mapcar #'object-state-object saved)))
    (dolist (object (objects world))
      (unless (member object saved-objects)
        (remove-object world object)))
    (let ((recreated nil))
      (dolist (entry saved)
        (let ((object (object-state-object entry)))
          (unless (eq world (world object))
            (put-object-back world object)
            (setf recreated t))))
      (setf (object-order world) (reverse saved-objects))
      (dolist (entry saved)
        (let ((object (object-state-object entry)))
          (setf (object-attachment object) (and (object-state-attachment entry)
                                                (copy-attachment (object-state-attachment entry)))
                (attached-objects object) (copy-list (object-state-attached-objects entry)))
          (set-attached-kinds object (object-attachment object))
          (when (typep object 'robot-object)
            (setf (root-pose object) (object-state-root-pose entry)
                  (joint-positions object) (copy-seq (object-state-joint-positions entry)))
            (ffi:compute-link-poses (kinematic-model object) (joint-positions object)
                                    (link-poses object)))))
      ;; Objects put back have new bodies: from now on the state restores those.
      (when recreated
        (setf (world-state-bodies state) (all-body-handles saved-objects)))
      (ffi:set-bodies-states (world-state-bodies state) (world-state-body-states state))))
  (ffi:reset-physics-simulation (physics-world world))
  world)

(defmacro with-stored-world ((&optional (world '*current-bullet-world*)) &body body)
  "Run BODY and put WORLD back into the state it was in before, however BODY exits."
  (let ((state (gensym "STATE")))
    `(let ((,state (world-state ,world)))
       (unwind-protect (progn ,@body)
         (restore-world-state ,state)))))
