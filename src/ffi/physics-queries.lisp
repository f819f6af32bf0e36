;;;; Queries of a physics world: contacts, contact tests (single and batched), closest points, rays.

(in-package #:cram-xform.ffi)

(defstruct (contact-point (:constructor make-contact-point
                              (body-a body-b position-a position-b normal-on-b distance)))
  "A contact between two bodies: DISTANCE is negative for penetration, positive
for a gap; NORMAL-ON-B points from B towards A; positions are in the world frame."
  (body-a 0 :type (unsigned-byte 64))
  (body-b 0 :type (unsigned-byte 64))
  (position-a nil :type double-array)
  (position-b nil :type double-array)
  (normal-on-b nil :type double-array)
  (distance 0d0 :type double-float))

(setf (documentation 'contact-point-body-a 'function) "The first body of the contact."
      (documentation 'contact-point-body-b 'function) "The second body of the contact."
      (documentation 'contact-point-position-a 'function) "The contact point on body A."
      (documentation 'contact-point-position-b 'function) "The contact point on body B."
      (documentation 'contact-point-normal-on-b 'function) "The normal on B, towards A."
      (documentation 'contact-point-distance 'function)
      "The signed distance: negative is penetration depth.")

(setf (documentation 'contact-point-p 'function) "True for a `contact-point'.")

(defstruct (ray-hit (:constructor make-ray-hit (body position normal fraction)))
  "The first body a ray hit, where, the surface normal there, and the fraction
of the ray's length at which it hit."
  (body 0 :type (unsigned-byte 64))
  (position nil :type double-array)
  (normal nil :type double-array)
  (fraction 0d0 :type double-float))

(setf (documentation 'ray-hit-body 'function) "The body the ray hit."
      (documentation 'ray-hit-position 'function) "Where the ray hit, in the world frame."
      (documentation 'ray-hit-normal 'function) "The surface normal where the ray hit."
      (documentation 'ray-hit-fraction 'function) "How far along the ray it hit, 0 to 1.")

(setf (documentation 'ray-hit-p 'function) "True for a `ray-hit'.")

(defun read-doubles (pointer count)
  "COUNT doubles at the foreign POINTER as a double array."
  (let ((values (make-double-array count)))
    (dotimes (i count values)
      (setf (aref values i) (cffi:mem-aref pointer :double i)))))

(defun read-contact (pointer)
  "The `contact-point' of the contact-info struct at POINTER."
  (cffi:with-foreign-slots ((body-a body-b distance) pointer (:struct contact-info))
    (make-contact-point body-a body-b
                        (read-doubles (cffi:foreign-slot-pointer pointer '(:struct contact-info)
                                                                 'position-a)
                                      3)
                        (read-doubles (cffi:foreign-slot-pointer pointer '(:struct contact-info)
                                                                 'position-b)
                                      3)
                        (read-doubles (cffi:foreign-slot-pointer pointer '(:struct contact-info)
                                                                 'normal-on-b)
                                      3)
                        distance)))

(defun collect-contacts (query)
  "Call QUERY with a capacity and a contact buffer and a count pointer until
the buffer holds every contact; the list of `contact-point's."
  (let ((capacity 16))
    (loop
      (cffi:with-foreign-objects ((contacts '(:struct contact-info) capacity) (count :int32))
        (funcall query capacity contacts count)
        (let ((total (cffi:mem-ref count :int32)))
          (when (<= total capacity)
            (return (loop for i below total
                          collect (read-contact
                                   (cffi:mem-aptr contacts '(:struct contact-info) i)))))
          (setf capacity total))))))

(defun body-contacts (body &key (max-distance 0d0))
  "The `contact-point's of BODY (always body A) with every other body nearer
than MAX-DISTANCE (0: touching or penetrating)."
  (collect-contacts (lambda (capacity contacts count)
                      (check-status (%body-contacts body (float max-distance 1d0) capacity
                                                    contacts count)))))

(defun body-pair-contacts (body-a body-b &key (max-distance 0d0))
  "The `contact-point's between BODY-A and BODY-B nearer than MAX-DISTANCE."
  (collect-contacts (lambda (capacity contacts count)
                      (check-status (%body-pair-contacts body-a body-b (float max-distance 1d0)
                                                         capacity contacts count)))))

(defun body-closest-points (body-a body-b &key (max-distance 1d0))
  "The `contact-point' of least distance between BODY-A and BODY-B when they
are nearer than MAX-DISTANCE, else NIL."
  (cffi:with-foreign-objects ((contact '(:struct contact-info)) (found :int32))
    (check-status (%body-closest-points body-a body-b (float max-distance 1d0) contact found))
    (when (plusp (cffi:mem-ref found :int32))
      (read-contact contact))))

(defun world-contacts (world &key (max-distance 0d0))
  "The `contact-point's of all pairs of bodies of WORLD the simulation
considers (collision groups and masks apply), nearer than MAX-DISTANCE."
  (collect-contacts (lambda (capacity contacts count)
                      (check-status (%world-contacts (physics-world-handle world)
                                                     (float max-distance 1d0) capacity
                                                     contacts count)))))

(deftype contact-flags (&optional (length '*))
  "A simple vector of 32-bit flags, 1 where a contact test found contact."
  `(simple-array (signed-byte 32) (,length)))

(defun bodies-contact-test (bodies margin &optional flags)
  "For each of BODIES (a `body-handle-array'), 1 in FLAGS (a `contact-flags'
vector, new when not given) when it is nearer than MARGIN to any other body,
else 0.  One call into bullet-wrapper for all of them.  Returns FLAGS."
  (let ((flags (or flags (make-array (length bodies) :element-type '(signed-byte 32)))))
    (cffi:with-pointer-to-vector-data (handles bodies)
      (cffi:with-pointer-to-vector-data (results flags)
        (check-status (%bodies-contact-test (length bodies) handles (float margin 1d0) results))))
    flags))

(defun body-pairs-contact-test (bodies-a bodies-b margin &optional flags)
  "For each pair (BODIES-A[i], BODIES-B[i]) of `body-handle-array's, 1 in FLAGS
when the two are nearer than MARGIN, else 0.  Returns FLAGS."
  (assert (= (length bodies-a) (length bodies-b)) ()
          "body-pairs-contact-test: ~d bodies A but ~d bodies B." (length bodies-a)
          (length bodies-b))
  (let ((flags (or flags (make-array (length bodies-a) :element-type '(signed-byte 32)))))
    (cffi:with-pointer-to-vector-data (handles-a bodies-a)
      (cffi:with-pointer-to-vector-data (handles-b bodies-b)
        (cffi:with-pointer-to-vector-data (results flags)
          (check-status (%body-pairs-contact-test (length bodies-a) handles-a handles-b
                                                  (float margin 1d0) results)))))
    flags))

(defun bodies-touching (bodies margin &key skip-same-object)
  "The distinct bodies each of BODIES (a `body-handle-array') is nearer to than
MARGIN, as a list of (body . other) conses.  With SKIP-SAME-OBJECT, a body's
fellows of the same (nonzero) object id are left out."
  (let ((capacity (* 4 (max 1 (length bodies)))))
    (cffi:with-pointer-to-vector-data (handles bodies)
      (loop
        (cffi:with-foreign-objects ((pairs :uint64 (* 2 capacity)) (count :int32))
          (check-status (%bodies-touching (length bodies) handles (float margin 1d0)
                                          (if skip-same-object 1 0) capacity pairs count))
          (let ((total (cffi:mem-ref count :int32)))
            (when (<= total capacity)
              (return (loop for i below total
                            collect (cons (cffi:mem-aref pairs :uint64 (* 2 i))
                                          (cffi:mem-aref pairs :uint64 (1+ (* 2 i)))))))
            (setf capacity total)))))))

(defun read-ray-hit (pointer)
  "The `ray-hit' of the ray-hit-info struct at POINTER, or NIL for no hit."
  (let ((body (cffi:foreign-slot-value pointer '(:struct ray-hit-info) 'body)))
    (unless (zerop body)
      (make-ray-hit body
                    (read-doubles (cffi:foreign-slot-pointer pointer '(:struct ray-hit-info)
                                                             'position)
                                  3)
                    (read-doubles (cffi:foreign-slot-pointer pointer '(:struct ray-hit-info)
                                                             'normal)
                                  3)
                    (cffi:foreign-slot-value pointer '(:struct ray-hit-info) 'fraction)))))

(defun ray-test (world from to)
  "The `ray-hit' of the first body of WORLD that the ray FROM -> TO (three
reals each) hits, or NIL."
  (let ((start (to-double-array from))
        (end (to-double-array to)))
    (with-double-pointers ((start-pointer start) (end-pointer end))
      (cffi:with-foreign-object (hit '(:struct ray-hit-info))
        (check-status (%world-ray-test (physics-world-handle world) start-pointer end-pointer hit))
        (read-ray-hit hit)))))

(defun ray-test-batch (world rays &optional bodies hits)
  "Cast every ray of RAYS (a double array, from x y z then to x y z per ray)
in WORLD with one call into bullet-wrapper.  Returns two values: BODIES, a
`body-handle-array' of the body each ray hit first (0: none), and HITS, a
double array of 7 per ray: the hit point, the normal there and the fraction
of the ray (see `ray-batch-hit').  Both are made when not given."
  (let* ((count (floor (length rays) 6))
         (bodies (or bodies (make-array count :element-type '(unsigned-byte 64))))
         (hits (or hits (make-double-array (* 7 count)))))
    (assert (and (>= (length bodies) count) (>= (length hits) (* 7 count))) ()
            "ray-test-batch: room for ~d results is needed." count)
    (with-double-pointers ((ray-pointer rays) (hit-pointer hits))
      (cffi:with-pointer-to-vector-data (body-pointer bodies)
        (check-status (%world-ray-test-batch (physics-world-handle world) count ray-pointer
                                             body-pointer hit-pointer))))
    (values bodies hits)))

(defun ray-batch-hit (bodies hits index)
  "The `ray-hit' of ray INDEX of a `ray-test-batch' result BODIES and HITS, or NIL."
  (let ((body (aref bodies index))
        (start (* 7 index)))
    (unless (zerop body)
      (make-ray-hit body (subseq hits start (+ start 3)) (subseq hits (+ start 3) (+ start 6))
                    (aref hits (+ start 6))))))
