;;;; Tests of location designator resolution: generators by priority, validators' verdicts, next-solution, unknown properties.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(defun numbered-poses (start)
  "The endless lazy list of poses at x = START, START+1, ..."
  (cut:lazy-list ((x start))
    (cut:cont (cl-tf:make-pose (cl-tf:make-3d-vector x 0 0) (cl-tf:make-identity-rotation)) (1+ x))))

(defun pose-x (pose)
  "The x of POSE's origin."
  (cl-tf:x (cl-tf:origin pose)))

(defun register-counting-generator (&key (priority 10) (start 0) (name 'counting))
  "Register the generator NAME of numbered poses from START for (counting t) locations."
  (desig:register-location-generator
   name (lambda (designator)
          (and (desig:desig-prop-value designator :counting) (numbered-poses start)))
   :priority priority :properties '(:counting)))

(test a-generator-s-solutions-are-walked-by-next-solution
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (let* ((designator (desig:a location (counting t)))
           (first (desig:reference designator))
           (next (desig:next-solution designator))
           (after (desig:next-solution next)))
      (is (= 0 (pose-x first)))
      (is (eq first (desig:reference designator)))
      (is (= 1 (pose-x (desig:reference next))))
      (is (= 2 (pose-x (desig:reference after))))
      (is (eq next (desig:next-solution designator)))
      (is (desig:desig-equal designator after))
      (is (eq after (desig:current-desig designator)))
      (is (equal '(0d0 1d0 2d0 3d0)
                 (mapcar #'pose-x (cut:force-ll (cut:lazy-take 4 (desig:designator-solutions designator)))))))))

(test generators-run-by-priority-and-their-solutions-are-appended
  (with-location-resolvers (:keep nil)
    (desig:register-location-generator 'late (lambda (designator) (declare (ignore designator))
                                               (list (cl-tf:make-identity-pose)))
                                       :priority 20 :properties '(:counting))
    (desig:register-location-generator 'early (lambda (designator) (declare (ignore designator))
                                                (list (cl-tf:make-pose (cl-tf:make-3d-vector 5 0 0)
                                                                       (cl-tf:make-identity-rotation))))
                                       :priority 5 :properties '(:counting))
    (is (equal '(early late) (desig:location-generators)))
    (let ((designator (desig:a location (counting t))))
      (is (equal '(5d0 0d0) (mapcar #'pose-x (cut:force-ll (desig:designator-solutions designator)))))
      (is (null (desig:next-solution (desig:next-solution designator)))))))

(test validators-reject-accept-or-leave-it-to-the-others
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (desig:register-location-validator 'odd-rejector
                                       (lambda (designator pose) (declare (ignore designator))
                                         (if (oddp (round (pose-x pose))) :reject :unknown)))
    (desig:register-location-validator 'small-maybe-rejector
                                       (lambda (designator pose) (declare (ignore designator))
                                         (if (< (pose-x pose) 4) :maybe-reject :unknown)))
    (desig:register-location-validator 'two-acceptor
                                       (lambda (designator pose) (declare (ignore designator))
                                         (if (= 2 (pose-x pose)) :accept :unknown)))
    (is (equal '(2d0 4d0 6d0 8d0)
               (mapcar #'pose-x (cut:force-ll (cut:lazy-take 4 (desig:designator-solutions
                                                                 (desig:a location (counting t))))))))
    (let ((desig:*disabled-location-validators* '(odd-rejector small-maybe-rejector)))
      (is (= 0 (pose-x (desig:reference (desig:a location (counting t)))))))))

(test anything-but-a-verdict-rejects
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (desig:register-location-validator 'nil-validator
                                       (lambda (designator pose) (declare (ignore designator))
                                         (if (< (pose-x pose) 3) nil :unknown)))
    (is (= 3 (pose-x (desig:reference (desig:a location (counting t))))))))

(test solutions-end-after-too-many-rejections-in-a-row
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (desig:register-location-validator 'few-acceptor
                                       (lambda (designator pose) (declare (ignore designator))
                                         (if (member (round (pose-x pose)) '(0 10 100)) :unknown :reject)))
    (let ((desig:*location-generator-max-retries* 20))
      (is (equal '(0d0 10d0) (mapcar #'pose-x (cut:force-ll (desig:designator-solutions
                                                              (desig:a location (counting t))))))))
    (let ((desig:*location-generator-max-retries* 5))
      (let ((designator (desig:a location (counting t))))
        (is (= 0 (pose-x (desig:reference designator))))
        (is (null (desig:next-solution designator)))))))

(test a-designator-nothing-solves-is-a-designator-error
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (desig:register-location-validator 'rejector (lambda (designator pose)
                                                   (declare (ignore designator pose))
                                                   :reject))
    (let ((designator (desig:a location (counting t))))
      (signals desig:designator-error (desig:reference designator))
      (handler-case (desig:reference designator)
        (desig:designator-error (error)
          (is (eq designator (desig:designator-error-designator error))))))))

(test an-unknown-property-is-a-designator-error-naming-it
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (let ((designator (desig:a location (counting t) (colour blue) (smell sweet))))
      (handler-case (progn (desig:reference designator)
                           (fail "An unknown property was resolved."))
        (desig:designator-error (error)
          (let* ((message (princ-to-string error))
                 (unknown (subseq message 0 (search "(they" message))))
            (is (search ":colour" unknown))
            (is (search ":smell" unknown))
            (is (not (search ":counting" unknown)))
            (is (search ":counting" message))))))))

(test a-validator-s-properties-are-understood-too
  (with-location-resolvers (:keep nil)
    (register-counting-generator)
    (desig:register-location-validator 'arm-validator
                                       (lambda (designator pose) (declare (ignore designator pose))
                                         :unknown)
                                       :properties '(:arm))
    (is (= 0 (pose-x (desig:reference (desig:a location (counting t) (arm left))))))
    (desig:unregister-location-validator 'arm-validator)
    (signals desig:designator-error (desig:reference (desig:a location (counting t) (arm left))))))

(test the-thesis-retry-idiom-walks-solutions-until-nil
  (with-location-resolvers (:keep nil)
    (desig:register-location-generator 'three
                                       (lambda (designator) (declare (ignore designator))
                                         (cut:lazy-take 3 (numbered-poses 0)))
                                       :properties '(:counting))
    (let ((?search-location (desig:a location (counting t)))
          (seen '()))
      (loop while ?search-location
            do (push (pose-x (desig:reference ?search-location)) seen)
               (setf ?search-location (handler-case (desig:next-solution ?search-location)
                                        (desig:designator-error () nil))))
      (is (equal '(2d0 1d0 0d0) seen)))))

(test the-registered-resolvers-can-be-listed-with-what-they-understand
  (let ((text (with-output-to-string (stream) (desig:describe-location-resolvers stream))))
    (is (search "surface-location-generator (:on :name :for)" text))
    (is (search "base-collision-validator" text))
    (is (< (search "pose-location-generator" text) (search "base-pose-location-generator" text)))))
