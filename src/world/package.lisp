;;;; The world layer's package: the projection world over Bullet.

(defpackage #:cram-xform.world
  (:use #:cl)
  (:nicknames #:btr)
  (:local-nicknames (#:ffi #:cram-xform.ffi))
  (:import-from #:cram-xform.ffi #:mesh-file-error #:mesh-file-error-path)
  (:export
   ;; conditions.lisp
   #:world-error #:world-error-message #:unknown-object-error #:unknown-object-error-name
   #:object-exists-error #:object-exists-error-name #:unknown-link-error
   #:unknown-link-error-object #:unknown-link-error-link #:joint-error #:joint-error-object
   #:joint-error-joint #:unknown-joint-error #:attachment-error
   #:mesh-file-error #:mesh-file-error-path
   ;; poses.lisp
   #:ensure-pose
   ;; world.lisp
   #:*current-bullet-world* #:bt-reasoning-world #:physics-world #:make-world #:destroy-world
   #:with-current-bullet-world #:with-new-world #:objects #:object #:find-object
   #:body-owner #:world-gravity #:live-worlds
   ;; shapes.lisp
   #:clear-shapes
   ;; objects.lisp
   #:object #:item #:name #:world #:object-id #:object-bodies #:item-types #:item-type
   #:pose #:object-pose #:object-mass #:aabb #:add-object #:remove-object
   ;; attachments.lisp
   #:attach-object #:detach-object #:detach-all-objects #:object-attached #:attached-objects
   #:object-attachment #:attachment-parent #:attachment-link #:attachment-offset
   ;; robot-model.lisp
   #:robot-object #:urdf #:link-pose #:link-names #:joint-names #:joint-state #:joint-states
   #:joint-limits #:set-robot-state-from-joints
   ;; world-state.lisp
   #:world-state #:world-state-world #:restore-world-state #:with-stored-world
   ;; simulation.lisp
   #:*simulation-time-step* #:simulate #:stable-p
   ;; contacts.lisp
   #:*contact-margin* #:contact-p #:find-objects-in-contact #:find-all-contacts
   #:robot-collisions #:robot-colliding-objects-without-attached
   ;; png.lisp
   #:write-png #:png-size
   ;; rendering.lisp
   #:camera #:camera-pose #:fov-y #:width #:height #:z-near #:z-far
   #:camera-image #:camera-image-width #:camera-image-height #:camera-image-rgb
   #:camera-image-depth #:camera-image-segmentation #:render-camera-view
   #:save-camera-view-png
   ;; visibility.lisp
   #:*visibility-threshold* #:object-visibility #:object-visibility-percentage
   #:object-visibility-occluding-objects #:calculate-object-visibility #:object-visible-p
   #:occluding-objects))
