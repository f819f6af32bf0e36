;;;; Tests of src/ffi/physics-queries.lisp: contacts, contact tests, closest points and ray tests.

(in-package #:cram-xform.ffi.tests)

(def-suite physics-queries :in ffi
  :description "Contact and ray queries of physics worlds.")

(in-suite physics-queries)

(defmacro with-query-scene ((world ground resting flying left right) &body body)
  "Run BODY in a world with the GROUND plane, a RESTING box on it, a FLYING box
in the air, and LEFT and RIGHT boxes (10 cm cubes) 5 cm apart in the air."
  `(ffi:with-physics-world (,world)
     (let* ((shape (ffi:make-box-shape 0.1d0 0.1d0 0.1d0))
            (,ground (add-ground ,world))
            (,resting (ffi:make-rigid-body ,world shape :kind :dynamic :mass 1
                                                        :pose (pose-at 0 0 0.05d0)))
            (,flying (ffi:make-rigid-body ,world shape :kind :kinematic :pose (pose-at 0 0 2)))
            (,left (ffi:make-rigid-body ,world shape :kind :kinematic :pose (pose-at 2 0 1)))
            (,right (ffi:make-rigid-body ,world shape :kind :kinematic :pose (pose-at 2.15d0 0 1))))
       (declare (ignorable ,ground ,resting ,flying ,left ,right))
       (ffi:step-physics-world ,world 0.01d0 10)
       ,@body)))

(test a-resting-box-touches-the-ground-and-a-flying-one-nothing
  (with-query-scene (world ground resting flying left right)
    (let ((contacts (ffi:body-contacts resting)))
      (is (plusp (length contacts)))
      (is (every (lambda (contact) (= ground (ffi:contact-point-body-b contact))) contacts))
      (is (every (lambda (contact) (= resting (ffi:contact-point-body-a contact))) contacts))
      (is (every (lambda (contact) (<= (ffi:contact-point-distance contact) 0)) contacts)))
    (is (null (ffi:body-contacts flying)))
    (is (null (ffi:body-contacts left)))))

(test a-resting-box-is-found-even-asleep
  (with-query-scene (world ground resting flying left right)
    (setf (ffi:body-activation resting) :sleeping)
    (is (plusp (length (ffi:body-pair-contacts resting ground))))))

(test a-margin-reaches-across-a-gap
  (with-query-scene (world ground resting flying left right)
    (is (null (ffi:body-pair-contacts left right :max-distance 0.01d0)))
    (is (plusp (length (ffi:body-pair-contacts left right :max-distance 0.1d0))))
    (let ((flags (ffi:body-pairs-contact-test (ffi:body-handle-array (list left left))
                                              (ffi:body-handle-array (list right ground))
                                              0.1d0)))
      (is (equalp #(1 0) flags)))))

(test closest-points-measure-the-gap
  (with-query-scene (world ground resting flying left right)
    (let ((nearest (ffi:body-closest-points left right :max-distance 1)))
      (is (< (abs (- 0.05d0 (ffi:contact-point-distance nearest))) 1d-3))
      (is (< (abs (- 2.05d0 (aref (ffi:contact-point-position-a nearest) 0))) 1d-3))
      (is (< (abs (- 2.1d0 (aref (ffi:contact-point-position-b nearest) 0))) 1d-3)))
    (is (null (ffi:body-closest-points left right :max-distance 0.01d0)))))

(test all-pairs-contacts-hold-the-resting-pair
  (with-query-scene (world ground resting flying left right)
    (let ((pairs (mapcar (lambda (contact)
                           (list (ffi:contact-point-body-a contact)
                                 (ffi:contact-point-body-b contact)))
                         (ffi:world-contacts world))))
      (is (find-if (lambda (pair) (and (member ground pair) (member resting pair))) pairs))
      (is (notany (lambda (pair) (member flying pair)) pairs)))))

(test batched-contact-tests-flag-the-touching-bodies
  (with-query-scene (world ground resting flying left right)
    (is (equalp #(1 0 0 0)
                (ffi:bodies-contact-test (ffi:body-handle-array (list resting flying left right))
                                         0)))
    (is (equalp #(1 0 1 1)
                (ffi:bodies-contact-test (ffi:body-handle-array (list resting flying left right))
                                         0.1d0)))
    (is (equal (list (cons resting ground))
               (ffi:bodies-touching (ffi:body-handle-array (list resting flying)) 0)))
    (ffi:set-body-object-id resting 3)
    (ffi:set-body-object-id ground 3)
    (is (equal (list (cons resting ground))
               (ffi:bodies-touching (ffi:body-handle-array (list resting)) 0)))
    (is (null (ffi:bodies-touching (ffi:body-handle-array (list resting)) 0
                                   :skip-same-object t)))))

(test a-ray-hits-the-first-body-in-its-way
  (with-query-scene (world ground resting flying left right)
    (let ((hit (ffi:ray-test world '(0 0 1) '(3 0 1))))
      (is (= left (ffi:ray-hit-body hit)))
      (is (numbers-near-p '(1.95d0 0 1) (ffi:ray-hit-position hit) 1d-6))
      (is (numbers-near-p '(-1 0 0) (ffi:ray-hit-normal hit) 1d-6))
      (is (< (abs (- 0.65d0 (ffi:ray-hit-fraction hit))) 1d-6)))
    (let ((hit (ffi:ray-test world '(3 0 1) '(0 0 1))))
      (is (= right (ffi:ray-hit-body hit))))
    (is (null (ffi:ray-test world '(0 5 1) '(3 5 1))))
    (is (= ground (ffi:ray-hit-body (ffi:ray-test world '(5 5 1) '(5 5 -1)))))))

(test batched-rays-equal-single-ones
  (with-query-scene (world ground resting flying left right)
    (let ((rays (ffi:double-array 0 0 1 3 0 1  0 5 1 3 5 1  0 0 3 0 0 -1)))
      (multiple-value-bind (bodies hits) (ffi:ray-test-batch world rays)
        (is (equalp (vector left 0 flying) bodies))
        (is (null (ffi:ray-batch-hit bodies hits 1)))
        (is (= 1 (aref hits 13)))
        (let ((single (ffi:ray-test world '(0 0 3) '(0 0 -1)))
              (batched (ffi:ray-batch-hit bodies hits 2)))
          (is (= flying (ffi:ray-hit-body batched)))
          (is (numbers-near-p (ffi:ray-hit-position single) (ffi:ray-hit-position batched) 0))
          (is (numbers-near-p (ffi:ray-hit-normal single) (ffi:ray-hit-normal batched) 0))
          (is (= (ffi:ray-hit-fraction single) (ffi:ray-hit-fraction batched))))))))
