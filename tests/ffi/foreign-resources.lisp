;;;; Tests of src/ffi/foreign-resources.lisp: foreign objects are freed on request, by finalizers, and without leaking.

(in-package #:cram-xform.ffi.tests)

(eval-when (:compile-toplevel :load-toplevel :execute)
  (sb-ext:add-package-local-nickname "FFI" "CRAM-XFORM.FFI" "CRAM-XFORM.FFI.TESTS"))

(def-suite foreign-resources :in ffi
  :description "Freeing bullet-wrapper objects from Lisp.")

(in-suite foreign-resources)

(defun resident-megabytes ()
  "The process's resident memory in MB, from /proc/self/status."
  (with-open-file (status "/proc/self/status")
    (loop for line = (read-line status nil)
          while line
          when (and (> (length line) 6) (string= "VmRSS:" line :end2 6))
            do (return (/ (parse-integer line :start 6 :junk-allowed t) 1024d0)))))

(defun make-world-of-boxes (shape count)
  "A new physics world with COUNT dynamic bodies of SHAPE in a row."
  (let ((world (ffi:make-physics-world)))
    (dotimes (i count world)
      (ffi:make-rigid-body world shape :kind :dynamic :mass 1
                                       :pose (list (* 0.3d0 i) 0 1 0 0 0 1)))))

(test destroying-twice-is-harmless-and-a-destroyed-world-is-refused
  (let ((world (ffi:make-physics-world)))
    (is (ffi:foreign-resource-alive-p world))
    (ffi:destroy-physics-world world)
    (ffi:destroy-physics-world world)
    (is (not (ffi:foreign-resource-alive-p world)))
    (signals ffi:invalid-handle-error (ffi:step-physics-world world 0.01d0))))

(test destroying-a-world-frees-its-bodies
  (let* ((shape (ffi:make-box-shape 0.1d0 0.1d0 0.1d0))
         (world (make-world-of-boxes shape 3))
         (body (first (ffi:physics-world-bodies world)))
         (before (ffi:live-object-count)))
    (ffi:destroy-physics-world world)
    (is (= (- before 4) (ffi:live-object-count)))
    (signals ffi:invalid-handle-error (ffi:body-pose body))
    (ffi:destroy-shape shape)))

(defun make-forgotten-world ()
  "Make a physics world and keep no reference to it."
  (ffi:make-physics-world)
  nil)

(test a-forgotten-world-is-freed-by-its-finalizer
  (let ((before (ffi:live-object-count)))
    (make-forgotten-world)
    (is (= (1+ before) (ffi:live-object-count)))
    ;; Finalizers run after a collection, in their own thread.
    (loop repeat 200
          until (= before (ffi:live-object-count))
          do (sb-ext:gc :full t)
             (sleep 0.01))
    (is (= before (ffi:live-object-count)))))

(test world-cycles-do-not-grow-resident-memory
  (let ((shape (ffi:make-box-shape 0.1d0 0.1d0 0.1d0))
        (objects (ffi:live-object-count)))
    (flet ((cycle ()
             (ffi:destroy-physics-world (make-world-of-boxes shape 100))))
      ;; The first cycles fill the allocators' free lists.
      (dotimes (i 200) (cycle))
      (sb-ext:gc :full t)
      (let ((before (resident-megabytes)))
        (dotimes (i 10000) (cycle))
        (sb-ext:gc :full t)
        (is (< (- (resident-megabytes) before) 50))
        (is (= objects (ffi:live-object-count)))))
    (ffi:destroy-shape shape)))
