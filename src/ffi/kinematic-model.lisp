;;;; Kinematic models: forward kinematics, chains, Jacobians and IK of a URDF, through bullet-wrapper.

(in-package #:cram-xform.ffi)

;;; Joint positions are (simple-array double-float (*)) vectors with one value
;;; per variable of the model (the revolute, continuous and prismatic joints
;;; that mimic nothing, in joint order), or per variable of a chain.  Poses are
;;; 7 doubles x y z qx qy qz qw; link poses are relative to the root link.

(deftype double-vector ()
  "A vector of double floats, as joint positions and poses are passed to bullet-wrapper."
  '(simple-array double-float (*)))

(defstruct (kinematic-model (:constructor %make-kinematic-model))
  "The kinematic tree of a URDF, held by bullet-wrapper."
  (handle 0 :type (unsigned-byte 64))
  (link-names #() :type simple-vector)
  (joint-count 0 :type fixnum)
  (variable-names #() :type simple-vector)
  (variable-joints #() :type simple-vector)
  (lower-limits (make-array 0 :element-type 'double-float) :type double-vector)
  (upper-limits (make-array 0 :element-type 'double-float) :type double-vector)
  (continuous (make-array 0 :element-type 'bit) :type simple-bit-vector)
  (variable-table (make-hash-table :test #'equal) :type hash-table)
  (chains (make-hash-table :test #'equal) :type hash-table)
  (lock (sb-thread:make-mutex :name "kinematic model chains")))

(setf (documentation 'kinematic-model-link-names 'function)
      "The names of the model's links, in link index order."
      (documentation 'kinematic-model-variable-names 'function)
      "The names of the joints that are the model's variables, in variable order."
      (documentation 'kinematic-model-variable-joints 'function)
      "The URDF joint index of each variable."
      (documentation 'kinematic-model-lower-limits 'function)
      "Each variable's lower limit (most-negative-double-float for continuous joints)."
      (documentation 'kinematic-model-upper-limits 'function)
      "Each variable's upper limit (most-positive-double-float for continuous joints)."
      (documentation 'kinematic-model-continuous 'function)
      "A bit per variable: 1 for continuous joints, which have no limits.")

(defstruct (kinematic-chain (:constructor %make-kinematic-chain))
  "A chain of a `kinematic-model' from a base link down to a tip link."
  (model nil :type kinematic-model)
  (index 0 :type fixnum)
  (base "" :type string)
  (tip "" :type string)
  (variables (make-array 0 :element-type 'fixnum) :type (simple-array fixnum (*))))

(setf (documentation 'kinematic-chain-model 'function) "The chain's `kinematic-model'."
      (documentation 'kinematic-chain-base 'function) "The name of the chain's base link."
      (documentation 'kinematic-chain-tip 'function) "The name of the chain's tip link."
      (documentation 'kinematic-chain-variables 'function)
      "The model variable index of each chain variable, from base to tip.")

(setf (documentation 'kinematic-model-p 'function) "True for a `kinematic-model'."
      (documentation 'kinematic-chain-p 'function) "True for a `kinematic-chain'.")

(defun live-handle (model)
  "MODEL's handle; an error when MODEL was destroyed."
  (let ((handle (kinematic-model-handle model)))
    (when (zerop handle)
      (error 'invalid-handle-error :status :cxb-invalid-handle :function 'live-handle
                                   :message "the kinematic model was destroyed"))
    handle))

(defun make-kinematic-model-of-urdf (urdf-handle link-names)
  "A new `kinematic-model' of the live URDF model URDF-HANDLE, whose links are
called LINK-NAMES.  It is destroyed by `destroy-kinematic-model' or, failing
that, when it is garbage."
  (cffi:with-foreign-objects ((out-model :uint64) (link-count :int32) (variable-count :int32)
                              (info '(:struct kinematic-variable-info)))
    (check-status (%kinematic-create urdf-handle out-model))
    (let ((handle (cffi:mem-ref out-model :uint64)))
      (check-status (%kinematic-counts handle link-count variable-count))
      (let* ((count (cffi:mem-ref variable-count :int32))
             (names (make-array count))
             (joints (make-array count))
             (lower (make-array count :element-type 'double-float))
             (upper (make-array count :element-type 'double-float))
             (continuous (make-array count :element-type 'bit))
             (table (make-hash-table :test #'equal)))
        (dotimes (i count)
          (check-status (%kinematic-variable handle i info))
          (flet ((slot (name) (cffi:foreign-slot-value info '(:struct kinematic-variable-info) name)))
            (let ((limited (= 1 (slot 'has-limits))))
              (setf (svref names i) (slot 'name)
                    (svref joints i) (slot 'joint)
                    (aref lower i) (if limited (slot 'lower) most-negative-double-float)
                    (aref upper i) (if limited (slot 'upper) most-positive-double-float)
                    (sbit continuous i) (if limited 0 1)
                    (gethash (svref names i) table) i))))
        (let ((model (%make-kinematic-model
                      :handle handle :link-names link-names
                      :joint-count (max 0 (1- (length link-names)))
                      :variable-names names :variable-joints joints
                      :lower-limits lower :upper-limits upper :continuous continuous
                      :variable-table table)))
          (trivial-garbage:finalize model (lambda () (%kinematic-destroy handle)))
          model)))))

(defun destroy-kinematic-model (model)
  "Free MODEL's native side now; MODEL may not be used after."
  (let ((handle (kinematic-model-handle model)))
    (unless (zerop handle)
      (trivial-garbage:cancel-finalization model)
      (setf (kinematic-model-handle model) 0)
      (check-status (%kinematic-destroy handle))))
  (values))

(defun kinematic-model-variable-count (model)
  "The number of MODEL's variables: the length of its joint position vectors."
  (length (kinematic-model-variable-names model)))

(defun kinematic-model-link-count (model)
  "The number of MODEL's links."
  (length (kinematic-model-link-names model)))

(defun kinematic-variable-index (model joint-name &key (errorp t))
  "The variable index of the joint JOINT-NAME in MODEL.  When it is not a
variable (unknown, fixed or a mimic joint): an error, or NIL when ERRORP is false."
  (or (gethash joint-name (kinematic-model-variable-table model))
      (and errorp
           (error 'bullet-wrapper-error
                  :status :cxb-not-found :function 'kinematic-variable-index
                  :message (format nil "~s is not a joint variable of the kinematic model"
                                   joint-name)))))

(defun kinematic-link-index (model link-name &key (errorp t))
  "The index of link LINK-NAME in MODEL (an error, or NIL when ERRORP is false, if none)."
  (or (position link-name (kinematic-model-link-names model) :test #'string=)
      (and errorp
           (error 'bullet-wrapper-error
                  :status :cxb-not-found :function 'kinematic-link-index
                  :message (format nil "the kinematic model has no link named ~s" link-name)))))

(defun double-vector (values &optional length)
  "VALUES (a sequence of reals) as a fresh `double-vector', checked to have LENGTH elements."
  (when (and length (/= (length values) length))
    (error 'bullet-wrapper-error
           :status :cxb-invalid-argument :function 'double-vector
           :message (format nil "~d values given where ~d are needed" (length values) length)))
  (map 'double-vector (lambda (value) (coerce value 'double-float)) values))

(defun ensure-double-vector (values length)
  "VALUES itself when it is a `double-vector' of LENGTH, else a copy as one."
  (if (and (typep values 'double-vector) (= (length values) length))
      values
      (double-vector values length)))

(defun make-joint-positions (model &optional joint-values)
  "A position vector of MODEL: zeros, with JOINT-VALUES, an alist of (joint-name
. value), set."
  (let ((positions (make-array (kinematic-model-variable-count model)
                               :element-type 'double-float :initial-element 0d0)))
    (loop for (name . value) in joint-values
          do (setf (aref positions (kinematic-variable-index model name))
                   (coerce value 'double-float)))
    positions))

(defun clamp-joint-positions (model positions)
  "A copy of POSITIONS with every limited joint's value moved into its limits;
the second value is how many values changed."
  (let ((clamped (copy-seq (ensure-double-vector positions (kinematic-model-variable-count model)))))
    (cffi:with-foreign-object (count :int32)
      (cffi:with-pointer-to-vector-data (pointer clamped)
        (check-status (%kinematic-clamp (live-handle model) pointer (length clamped) count)))
      (values clamped (cffi:mem-ref count :int32)))))

(defun all-joint-positions (model positions)
  "The position of every URDF joint of MODEL for POSITIONS, a `double-vector' in
joint index order: variables as given, mimic joints following, others 0."
  (let ((positions (ensure-double-vector positions (kinematic-model-variable-count model)))
        (result (make-array (kinematic-model-joint-count model) :element-type 'double-float)))
    (cffi:with-pointer-to-vector-data (in positions)
      (cffi:with-pointer-to-vector-data (out result)
        (check-status (%kinematic-joint-positions (live-handle model) in (length positions)
                                                  out (length result)))))
    result))

(defun compute-link-poses (model positions &optional result)
  "Forward kinematics of all of MODEL's links for POSITIONS: a `double-vector' of
7 * link-count doubles, link i's pose (relative to the root link) at 7i.
RESULT, a `double-vector' of that length, is filled and returned when given."
  (let* ((positions (ensure-double-vector positions (kinematic-model-variable-count model)))
         (link-count (kinematic-model-link-count model))
         (result (or result (make-array (* 7 link-count) :element-type 'double-float))))
    (declare (type double-vector result))
    (unless (= (length result) (* 7 link-count))
      (error 'bullet-wrapper-error :status :cxb-invalid-argument :function 'compute-link-poses
                                   :message "the result vector's length is not 7 * link count"))
    (cffi:with-pointer-to-vector-data (in positions)
      (cffi:with-pointer-to-vector-data (out result)
        (check-status (%kinematic-link-poses (live-handle model) in (length positions)
                                             out link-count))))
    result))

(defun compute-link-poses-batch (model positions batch &optional result)
  "Forward kinematics for BATCH position vectors laid end to end in POSITIONS (a
`double-vector'): BATCH * 7 * link-count doubles, filled into RESULT when given."
  (let* ((count (kinematic-model-variable-count model))
         (positions (ensure-double-vector positions (* batch count)))
         (link-count (kinematic-model-link-count model))
         (result (or result (make-array (* batch 7 link-count) :element-type 'double-float))))
    (declare (type double-vector result))
    (unless (= (length result) (* batch 7 link-count))
      (error 'bullet-wrapper-error :status :cxb-invalid-argument
                                   :function 'compute-link-poses-batch
                                   :message "the result vector's length is not batch * 7 * link count"))
    (cffi:with-pointer-to-vector-data (in positions)
      (cffi:with-pointer-to-vector-data (out result)
        (check-status (%kinematic-link-poses-batch (live-handle model) batch in count
                                                   out link-count))))
    result))

(defun link-pose-list (poses index)
  "Link INDEX's pose in POSES (as `compute-link-poses' returns them), as a list of 7 doubles."
  (loop for i from (* 7 index) below (* 7 (1+ index)) collect (aref poses i)))

(defun kinematic-chain (model base tip)
  "The chain of MODEL from link BASE (an ancestor of TIP) to link TIP, made once
and then reused."
  (let ((key (cons base tip)))
    (sb-thread:with-mutex ((kinematic-model-lock model))
      (or (gethash key (kinematic-model-chains model))
          (cffi:with-foreign-objects ((out-chain :int32) (count :int32))
            (check-status (%kinematic-chain (live-handle model) base tip out-chain))
            (let ((index (cffi:mem-ref out-chain :int32)))
              (check-status (%kinematic-chain-variables (live-handle model) index count
                                                        (cffi:null-pointer) 0))
              (let ((variables (make-array (cffi:mem-ref count :int32) :element-type 'fixnum)))
                (cffi:with-foreign-object (buffer :int32 (max 1 (length variables)))
                  (check-status (%kinematic-chain-variables (live-handle model) index count
                                                            buffer (length variables)))
                  (dotimes (i (length variables))
                    (setf (aref variables i) (cffi:mem-aref buffer :int32 i))))
                (setf (gethash key (kinematic-model-chains model))
                      (%make-kinematic-chain :model model :index index :base base :tip tip
                                             :variables variables)))))))))

(defun kinematic-chain-variable-count (chain)
  "The number of CHAIN's variables: the length of its position vectors."
  (length (kinematic-chain-variables chain)))

(defun kinematic-chain-variable-names (chain)
  "The joint names of CHAIN's variables, from base to tip."
  (map 'list (lambda (variable)
               (svref (kinematic-model-variable-names (kinematic-chain-model chain)) variable))
       (kinematic-chain-variables chain)))

(defun chain-positions (chain positions)
  "CHAIN's part of the model POSITIONS, a `double-vector' of chain positions."
  (map 'double-vector (lambda (variable) (aref positions variable))
       (kinematic-chain-variables chain)))

(defun chain-tip-pose (chain positions)
  "The pose of CHAIN's tip relative to its base for chain POSITIONS, 7 doubles."
  (let ((positions (ensure-double-vector positions (kinematic-chain-variable-count chain)))
        (pose (make-array 7 :element-type 'double-float)))
    (cffi:with-pointer-to-vector-data (in positions)
      (cffi:with-pointer-to-vector-data (out pose)
        (check-status (%kinematic-chain-pose (live-handle (kinematic-chain-model chain))
                                             (kinematic-chain-index chain)
                                             in (length positions) out))))
    pose))

(defun chain-jacobian (chain positions)
  "The geometric Jacobian of CHAIN at chain POSITIONS: a 6 x n double-float array
whose rows are the tip origin's linear then angular velocity in the base frame."
  (let* ((count (kinematic-chain-variable-count chain))
         (positions (ensure-double-vector positions count))
         (flat (make-array (* 6 count) :element-type 'double-float))
         (jacobian (make-array (list 6 count) :element-type 'double-float)))
    (cffi:with-pointer-to-vector-data (in positions)
      (cffi:with-pointer-to-vector-data (out flat)
        (check-status (%kinematic-chain-jacobian (live-handle (kinematic-chain-model chain))
                                                 (kinematic-chain-index chain) in count out))))
    (dotimes (row 6 jacobian)
      (dotimes (column count)
        (setf (aref jacobian row column) (aref flat (+ (* row count) column)))))))

(defun ik-outcome-keyword (code)
  "The keyword of the C API's IK outcome CODE."
  (ecase code (0 :solved) (1 :out-of-reach) (2 :joint-limits) (3 :not-converged)))

(defun fill-ik-options (options random-seed attempts max-iterations position-tolerance
                        orientation-tolerance)
  "Write the IK settings into the foreign cxb_ik_options OPTIONS."
  (setf (cffi:foreign-slot-value options '(:struct ik-options) 'random-seed)
        (ldb (byte 64 0) random-seed)
        (cffi:foreign-slot-value options '(:struct ik-options) 'max-attempts) attempts
        (cffi:foreign-slot-value options '(:struct ik-options) 'max-iterations) (or max-iterations 0)
        (cffi:foreign-slot-value options '(:struct ik-options) 'position-tolerance)
        (coerce (or position-tolerance 0) 'double-float)
        (cffi:foreign-slot-value options '(:struct ik-options) 'orientation-tolerance)
        (coerce (or orientation-tolerance 0) 'double-float)))

(defun solve-chain-ik (chain goal seed &key (random-seed (random (expt 2 62))) (attempts 20)
                                         max-iterations position-tolerance
                                         orientation-tolerance)
  "Solve CHAIN's inverse kinematics for GOAL, the tip's pose relative to the
base (7 doubles), by Levenberg-Marquardt within the joint limits from SEED
(chain positions), then from up to ATTEMPTS - 1 random configurations drawn
with RANDOM-SEED (by default drawn from `*random-state*').  Tolerances default
to 1e-5 m and 1e-5 rad.  Returns the chain positions (the best found, within the
limits; continuous joints nearest their seed values), the outcome (:solved,
:out-of-reach, :joint-limits or :not-converged), and a plist of :attempts,
:iterations, :position-error and :orientation-error."
  (let* ((count (kinematic-chain-variable-count chain))
         (goal (ensure-double-vector goal 7))
         (seed (ensure-double-vector seed count))
         (result (make-array count :element-type 'double-float)))
    (cffi:with-foreign-objects ((options '(:struct ik-options)) (info '(:struct ik-result)))
      (fill-ik-options options random-seed attempts max-iterations position-tolerance
                       orientation-tolerance)
      (cffi:with-pointer-to-vector-data (goal-pointer goal)
        (cffi:with-pointer-to-vector-data (seed-pointer seed)
          (cffi:with-pointer-to-vector-data (out result)
            (check-status (%kinematic-chain-ik (live-handle (kinematic-chain-model chain))
                                               (kinematic-chain-index chain) goal-pointer
                                               seed-pointer count options out info)))))
      (flet ((slot (name) (cffi:foreign-slot-value info '(:struct ik-result) name)))
        (values result (ik-outcome-keyword (slot 'outcome))
                (list :attempts (slot 'attempts) :iterations (slot 'iterations)
                      :position-error (slot 'position-error)
                      :orientation-error (slot 'orientation-error)))))))

(defun solve-chain-ik-batch (chain goals seeds batch
                             &key (random-seed (random (expt 2 62))) (attempts 20)
                               max-iterations position-tolerance orientation-tolerance)
  "Solve BATCH IK problems of CHAIN in one call: GOALS holds BATCH goal poses end
to end (7 doubles each), SEEDS BATCH chain position vectors.  Returns the
solutions end to end, a vector of the outcome keywords, and a vector of the
iterations each took.  Solve i uses the random seed RANDOM-SEED + i."
  (let* ((count (kinematic-chain-variable-count chain))
         (goals (ensure-double-vector goals (* 7 batch)))
         (seeds (ensure-double-vector seeds (* count batch)))
         (result (make-array (* count batch) :element-type 'double-float))
         (outcomes (make-array batch))
         (iterations (make-array batch :element-type 'fixnum))
         (result-size (cffi:foreign-type-size '(:struct ik-result))))
    (cffi:with-foreign-objects ((options '(:struct ik-options))
                                (infos :uint8 (* (max 1 batch) result-size)))
      (fill-ik-options options random-seed attempts max-iterations position-tolerance
                       orientation-tolerance)
      (cffi:with-pointer-to-vector-data (goal-pointer goals)
        (cffi:with-pointer-to-vector-data (seed-pointer seeds)
          (cffi:with-pointer-to-vector-data (out result)
            (check-status (%kinematic-chain-ik-batch (live-handle (kinematic-chain-model chain))
                                                     (kinematic-chain-index chain) batch
                                                     goal-pointer seed-pointer count options
                                                     out infos)))))
      (dotimes (i batch)
        (let ((info (cffi:inc-pointer infos (* i result-size))))
          (setf (svref outcomes i)
                (ik-outcome-keyword (cffi:foreign-slot-value info '(:struct ik-result) 'outcome))
                (aref iterations i)
                (cffi:foreign-slot-value info '(:struct ik-result) 'iterations)))))
    (values result outcomes iterations)))
