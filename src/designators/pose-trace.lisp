;;;; cl-tf objects in execution trace files: 3d-vectors, quaternions, poses, transforms and their stamped kinds, exactly.

(in-package #:cram-xform.designators)

;;; Each is saved as its double floats (and frames and stamp), which the
;;; trace writes readably, so a loaded pose equals the saved one to the bit.
;;; The stamped kinds are subtypes of the plain ones, so their methods are
;;; the more specific.

(defun vector-numbers (vector)
  "The coordinates of the 3d-vector VECTOR as a list."
  (list (cl-tf:x vector) (cl-tf:y vector) (cl-tf:z vector)))

(defun quaternion-numbers (quaternion)
  "The components x y z w of QUATERNION as a list."
  (list (cl-tf:x quaternion) (cl-tf:y quaternion) (cl-tf:z quaternion) (cl-tf:w quaternion)))

(defun numbers-vector (numbers)
  "The 3d-vector of the first three NUMBERS."
  (destructuring-bind (x y z &rest rest) numbers
    (declare (ignore rest))
    (cl-tf:make-3d-vector x y z)))

(defun numbers-quaternion (numbers)
  "The quaternion of the first four NUMBERS, x y z w."
  (destructuring-bind (x y z w &rest rest) numbers
    (declare (ignore rest))
    (cl-tf:make-quaternion x y z w)))

(defmethod cpl:encode-trace-object ((vector cl-tf:3d-vector))
  (list* :3d-vector (vector-numbers vector)))

(defmethod cpl:encode-trace-object ((point cl-tf:point-stamped))
  (list* :point-stamped (cl-tf:frame-id point) (cl-tf:stamp point) (vector-numbers point)))

(defmethod cpl:encode-trace-object ((quaternion cl-tf:quaternion))
  (list* :quaternion (quaternion-numbers quaternion)))

(defmethod cpl:encode-trace-object ((pose cl-tf:pose))
  (list* :pose (append (vector-numbers (cl-tf:origin pose))
                       (quaternion-numbers (cl-tf:orientation pose)))))

(defmethod cpl:encode-trace-object ((pose cl-tf:pose-stamped))
  (list* :pose-stamped (cl-tf:frame-id pose) (cl-tf:stamp pose)
         (append (vector-numbers (cl-tf:origin pose))
                 (quaternion-numbers (cl-tf:orientation pose)))))

(defmethod cpl:encode-trace-object ((transform cl-tf:transform))
  (list* :transform (append (vector-numbers (cl-tf:translation transform))
                            (quaternion-numbers (cl-tf:rotation transform)))))

(defmethod cpl:encode-trace-object ((transform cl-tf:transform-stamped))
  (list* :transform-stamped (cl-tf:frame-id transform) (cl-tf:child-frame-id transform)
         (cl-tf:stamp transform)
         (append (vector-numbers (cl-tf:translation transform))
                 (quaternion-numbers (cl-tf:rotation transform)))))

(defmethod cpl:decode-trace-object ((type (eql :3d-vector)) data)
  (numbers-vector data))

(defmethod cpl:decode-trace-object ((type (eql :point-stamped)) data)
  (destructuring-bind (frame-id stamp &rest numbers) data
    (cl-tf:make-point-stamped frame-id stamp (numbers-vector numbers))))

(defmethod cpl:decode-trace-object ((type (eql :quaternion)) data)
  (numbers-quaternion data))

(defmethod cpl:decode-trace-object ((type (eql :pose)) data)
  (cl-tf:make-pose (numbers-vector data) (numbers-quaternion (nthcdr 3 data))))

(defmethod cpl:decode-trace-object ((type (eql :pose-stamped)) data)
  (destructuring-bind (frame-id stamp &rest numbers) data
    (cl-tf:make-pose-stamped frame-id stamp (numbers-vector numbers)
                             (numbers-quaternion (nthcdr 3 numbers)))))

(defmethod cpl:decode-trace-object ((type (eql :transform)) data)
  (cl-tf:make-transform (numbers-vector data) (numbers-quaternion (nthcdr 3 data))))

(defmethod cpl:decode-trace-object ((type (eql :transform-stamped)) data)
  (destructuring-bind (frame-id child-frame-id stamp &rest numbers) data
    (cl-tf:make-transform-stamped frame-id child-frame-id stamp (numbers-vector numbers)
                                  (numbers-quaternion (nthcdr 3 numbers)))))
