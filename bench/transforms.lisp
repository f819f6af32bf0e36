;;;; Benchmarks of the transforms layer: the operations of the IK and projection hot paths.

(defpackage #:cram-xform.transforms.bench
  (:use #:cl #:cram-xform.bench))

(in-package #:cram-xform.transforms.bench)

(defparameter *operations-per-call* 10000
  "How many operations one timed call performs, so that the loop's own cost is small.")

(defmacro operations-of (form)
  "The operations per second of FORM, evaluated `*operations-per-call*' times a call;
its result is kept, so that the compiler cannot drop it."
  (alexandria:with-gensyms (result)
    `(let ((,result nil))
       (prog1 (operations-per-second (lambda ()
                                       (dotimes (index *operations-per-call*)
                                         (setf ,result ,form)))
                                     :operations-per-call *operations-per-call*)
         (assert ,result)))))

(defmacro bytes-per-operation (form)
  "The bytes one evaluation of FORM allocates, averaged over `*operations-per-call*'."
  (alexandria:with-gensyms (result before)
    `(let ((,result nil)
           (,before (sb-ext:get-bytes-consed)))
       (dotimes (index *operations-per-call*)
         (setf ,result ,form))
       (assert ,result)
       (/ (- (sb-ext:get-bytes-consed) ,before) (float *operations-per-call* 1d0)))))

(define-benchmark transforms-hot-paths (:layer :transforms)
  (let* ((rotation (cl-tf:euler->quaternion :ax 0.3 :ay -0.2 :az 1.1))
         (other (cl-tf:euler->quaternion :ax -1.0 :ay 0.5 :az 0.1))
         (transform (cl-tf:make-transform (cl-tf:make-3d-vector 1 2 3) rotation))
         (other-transform (cl-tf:make-transform (cl-tf:make-3d-vector -1 0.5 2) other))
         (pose (cl-tf:make-pose (cl-tf:make-3d-vector 0.5 0 1) other))
         (point (cl-tf:make-3d-vector 0.4 -0.3 1.2)))
    (figure "transform-point per second" (operations-of (cl-tf:transform-point transform point))
            "1/s")
    (figure "transform* of two transforms per second"
            (operations-of (cl-tf:transform* transform other-transform)) "1/s")
    (figure "transform-inv per second" (operations-of (cl-tf:transform-inv transform)) "1/s")
    (figure "transform-pose per second" (operations-of (cl-tf:transform-pose transform pose))
            "1/s")
    (figure "rotate per second" (operations-of (cl-tf:rotate rotation point)) "1/s")
    (figure "q* per second" (operations-of (cl-tf:q* rotation other)) "1/s")
    (figure "slerp per second" (operations-of (cl-tf:slerp rotation other 0.3)) "1/s")
    (figure "euler->quaternion per second"
            (operations-of (cl-tf:euler->quaternion :ax 0.1 :ay 0.2 :az 0.3)) "1/s")
    (figure "pose-distance per second" (operations-of (cl-tf:pose-distance pose pose)) "1/s")
    (figure "bytes allocated by transform-point"
            (bytes-per-operation (cl-tf:transform-point transform point)) "B"
            "32: the resulting vector only")
    (figure "bytes allocated by transform*"
            (bytes-per-operation (cl-tf:transform* transform other-transform)) "B"
            "112: the result and its two parts")))
