;;;; Tests of src/world/world.lisp: making worlds, the current world, finding objects, freeing.

(in-package #:cram-xform.world.tests)

(def-suite worlds :in world
  :description "Worlds and their objects by name.")

(in-suite worlds)

(defun ffi-array (length)
  "A new double array of LENGTH zeros."
  (cram-xform.ffi:make-double-array length))

(defun at (x y z &optional (yaw 0))
  "The pose at X Y Z turned by YAW about z."
  (cl-tf:make-pose (cl-tf:make-3d-vector x y z)
                   (cl-tf:axis-angle->quaternion (cl-tf:make-3d-vector 0 0 1) yaw)))

(defun near-p (a b &optional (tolerance 1d-6))
  "True when the reals A and B differ by at most TOLERANCE."
  (<= (abs (- a b)) tolerance))

(defun z-of (object)
  "The height of OBJECT's origin."
  (cl-tf:z (cl-tf:origin (btr:pose object))))

(defun add-floor (world)
  "The static plane z = 0 in WORLD."
  (btr:add-object world :static-plane :floor nil))

(test with-new-world-binds-the-current-world
  (btr:with-new-world (world)
    (is (eq world btr:*current-bullet-world*))
    (is (null (btr:objects world))))
  (is (null btr:*current-bullet-world*)))

(test objects-are-found-by-name-and-unknown-names-are-named
  (btr:with-new-world (world)
    (let ((box (btr:add-object world :box :box-1 (at 0 0 1))))
      (is (eq box (btr:object world :box-1)))
      (is (eq box (btr:find-object :box-1)))
      (is (null (btr:object world :box-2)))
      (let ((condition (handler-case (btr:find-object :box-2)
                         (btr:unknown-object-error (error) error))))
        (is (eq :box-2 (btr:unknown-object-error-name condition)))
        (is (search "BOX-2" (princ-to-string condition)))))))

(test objects-are-listed-in-the-order-they-were-added
  (btr:with-new-world (world)
    (btr:add-object world :box :a (at 0 0 1))
    (btr:add-object world :sphere :b (at 1 0 1))
    (btr:add-object world :cylinder :c (at 2 0 1))
    (is (equal '(:a :b :c) (mapcar #'btr:name (btr:objects world))))))

(test destroying-a-world-frees-its-bodies
  (let ((before (cram-xform.ffi:live-object-count)))
    (btr:with-new-world (world)
      (dotimes (i 10)
        (btr:add-object world :box i (at i 0 1)))
      (is (< before (cram-xform.ffi:live-object-count))))
    (is (>= before (cram-xform.ffi:live-object-count)))))

(test live-worlds-are-the-worlds-not-destroyed-yet
  (let ((world (btr:make-world)))
    (is (member world (btr:live-worlds)))
    (btr:destroy-world world)
    (is (not (member world (btr:live-worlds))))))

(test a-process-exiting-with-live-worlds-and-renderers-exits-cleanly
  (let ((setup (format nil "(load ~s)"
                       (namestring (cram-xform.tests:project-file "tools/setup.lisp"))))
        (load "(progn (cl-user::load-dependencies) (asdf:load-system \"cram-xform/world\"))")
        (worlds "(progn
 (defvar cl-user::*worlds*
   (loop repeat 3 collect
     (let ((world (btr:make-world)))
       (btr:add-object world :box :box (cl-tf:make-pose (cl-tf:make-3d-vector 2 0 0)
                                                        (cl-tf:make-identity-rotation))
                       :size '(0.2 0.2 0.2) :mass 0)
       (btr:render-camera-view world (cl-tf:make-identity-pose))
       world)))
 (format t \"rendered~%\"))"))
    (multiple-value-bind (output error-output status)
        (uiop:run-program (list "sbcl" "--noinform" "--non-interactive" "--no-userinit"
                                "--eval" setup "--eval" load "--eval" worlds)
                          :output :string :error-output :string :ignore-error-status t)
      (is (search "rendered" output))
      (is (not (search "CORRUPTION" (concatenate 'string output error-output))))
      (is (zerop status)))))

(test gravity-can-be-given
  (btr:with-new-world (world :gravity '(0 0 -1))
    (is (near-p -1 (cl-tf:z (btr:world-gravity world))))))

(defun resident-megabytes ()
  "The process's resident memory in MB, from /proc/self/status."
  (with-open-file (status "/proc/self/status")
    (loop for line = (read-line status nil)
          while line
          when (and (> (length line) 6) (string= "VmRSS:" line :end2 6))
            do (return (/ (parse-integer line :start 6 :junk-allowed t) 1024d0)))))

(defun settled-live-object-count ()
  "The number of live native objects once garbage collection and the
finalizers it queues (which free what earlier tests dropped) have settled."
  (let ((previous -1))
    (dotimes (attempt 50 previous)
      (sb-ext:gc :full t)
      (sleep 0.02)
      (let ((count (cram-xform.ffi:live-object-count)))
        (when (= count previous)
          (return count))
        (setf previous count)))))

(test worlds-of-a-hundred-objects-come-and-go-without-leaking
  (flet ((cycle ()
           (btr:with-new-world (world)
             (dotimes (i 100)
               (btr:add-object world :box i (at (* 0.3d0 (mod i 10)) (* 0.3d0 (floor i 10)) 0.1d0)
                               :size '(0.2d0 0.2d0 0.2d0) :mass 1)))))
    (cycle)
    (let ((objects (settled-live-object-count))
          (before (resident-megabytes)))
      (dotimes (i 1000) (cycle))
      (is (= objects (settled-live-object-count)))
      (is (< (- (resident-megabytes) before) 50)))))
