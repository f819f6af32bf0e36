;;;; The bindings: one Lisp definition for each function of cram_xform_bullet.h, in its order.

(in-package #:cram-xform.ffi)

;;; ---- physics: worlds, shapes, bodies, queries (physics owner) ----
;;; ---- end of physics ----

;;; ---- rendering (physics owner) ----
;;; ---- end of rendering ----

;;; ---- URDF models (model owner) ----
;;; ---- end of URDF models ----

;;; ---- kinematics (model owner) ----
;;; ---- end of kinematics ----
