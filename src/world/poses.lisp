;;;; Poses between their Lisp form (cl-tf poses) and the 7-double arrays of bullet-wrapper, and composing those.

(in-package #:cram-xform.world)

(deftype pose-array ()
  "Poses as bullet-wrapper takes them: x y z qx qy qz qw, one after the other."
  '(simple-array double-float (*)))

(defun ensure-pose (pose)
  "POSE as a cl-tf pose: a pose itself, a list ((x y z) (qx qy qz qw)) as CRAM
writes them, a list of 7 reals, or NIL for the identity."
  (etypecase pose
    (cl-tf:pose pose)
    (null (cl-tf:make-identity-pose))
    (cons
     (if (and (= 2 (length pose)) (listp (first pose)))
         (destructuring-bind ((x y z) &optional ((qx qy qz qw) '(0 0 0 1))) pose
           (cl-tf:make-pose (cl-tf:make-3d-vector x y z)
                            (cl-tf:normalize (cl-tf:make-quaternion qx qy qz qw))))
         (let ((pose (cl-tf:list->pose pose)))
           (cl-tf:make-pose (cl-tf:origin pose) (cl-tf:normalize (cl-tf:orientation pose))))))))

(defun pose->array (pose &optional (array (ffi:make-double-array 7)) (start 0))
  "Write the cl-tf POSE into ARRAY at START (7 doubles); returns ARRAY."
  (declare (type pose-array array) (type fixnum start))
  (let ((origin (cl-tf:origin pose))
        (orientation (cl-tf:orientation pose)))
    (setf (aref array start) (cl-tf:x origin)
          (aref array (+ start 1)) (cl-tf:y origin)
          (aref array (+ start 2)) (cl-tf:z origin)
          (aref array (+ start 3)) (cl-tf:x orientation)
          (aref array (+ start 4)) (cl-tf:y orientation)
          (aref array (+ start 5)) (cl-tf:z orientation)
          (aref array (+ start 6)) (cl-tf:w orientation)))
  array)

(defun array->pose (array &optional (start 0))
  "The cl-tf pose of the 7 doubles of ARRAY at START."
  (declare (type pose-array array) (type fixnum start))
  (cl-tf:make-pose (cl-tf:make-3d-vector (aref array start) (aref array (+ start 1))
                                         (aref array (+ start 2)))
                   (cl-tf:make-quaternion (aref array (+ start 3)) (aref array (+ start 4))
                                          (aref array (+ start 5)) (aref array (+ start 6)))))

(defun compose-poses (parent parent-start child child-start result result-start)
  "Write into RESULT at RESULT-START the pose CHILD (at CHILD-START, given in
the frame of PARENT) in the frame PARENT (at PARENT-START) is given in."
  (declare (type pose-array parent child result)
           (type fixnum parent-start child-start result-start)
           (optimize (speed 3) (safety 0)))
  (let ((px (aref parent parent-start)) (py (aref parent (+ parent-start 1)))
        (pz (aref parent (+ parent-start 2)))
        (ax (aref parent (+ parent-start 3))) (ay (aref parent (+ parent-start 4)))
        (az (aref parent (+ parent-start 5))) (aw (aref parent (+ parent-start 6)))
        (cx (aref child child-start)) (cy (aref child (+ child-start 1)))
        (cz (aref child (+ child-start 2)))
        (bx (aref child (+ child-start 3))) (by (aref child (+ child-start 4)))
        (bz (aref child (+ child-start 5))) (bw (aref child (+ child-start 6))))
    ;; The child's origin rotated by the parent's quaternion: v + 2w(q x v) + 2q x (q x v).
    (let* ((tx (* 2 (- (* ay cz) (* az cy))))
           (ty (* 2 (- (* az cx) (* ax cz))))
           (tz (* 2 (- (* ax cy) (* ay cx)))))
      (setf (aref result result-start) (+ px cx (* aw tx) (- (* ay tz) (* az ty)))
            (aref result (+ result-start 1)) (+ py cy (* aw ty) (- (* az tx) (* ax tz)))
            (aref result (+ result-start 2)) (+ pz cz (* aw tz) (- (* ax ty) (* ay tx)))))
    (setf (aref result (+ result-start 3)) (+ (* aw bx) (* ax bw) (* ay bz) (- (* az by)))
          (aref result (+ result-start 4)) (+ (* aw by) (- (* ax bz)) (* ay bw) (* az bx))
          (aref result (+ result-start 5)) (+ (* aw bz) (* ax by) (- (* ay bx)) (* az bw))
          (aref result (+ result-start 6)) (- (* aw bw) (* ax bx) (* ay by) (* az bz))))
  result)

(defun relative-pose (parent child)
  "The cl-tf pose CHILD (in the world) seen from the cl-tf pose PARENT."
  (cl-tf:transform->pose (cl-tf:transform* (cl-tf:transform-inv (cl-tf:pose->transform parent))
                                           (cl-tf:pose->transform child))))

(defun pose-in-frame (frame relative)
  "The cl-tf pose RELATIVE, given in the frame of the cl-tf pose FRAME, in the world."
  (cl-tf:transform-pose (cl-tf:pose->transform frame) relative))
