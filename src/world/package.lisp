;;;; The world layer's package: the projection world over Bullet.

(defpackage #:cram-xform.world
  (:use #:cl)
  (:nicknames #:btr))
