;;;; Tests of the designator protocol: properties, types, equating, chains and printing.

(in-package #:cram-xform.designators.tests)

(in-suite designators)

(test properties-are-the-description-and-desig-prop-value-reads-them
  (let ((designator (desig:make-designator :action '((:type :fetching) (:arm :left) (:arm :right)))))
    (is (equal '((:type :fetching) (:arm :left) (:arm :right)) (desig:properties designator)))
    (is (equal (desig:description designator) (desig:properties designator)))
    (is (eq :fetching (desig:desig-prop-value designator :type)))
    (is (eq :fetching (desig:desig-prop-value designator 'type)))
    (is (eq :left (desig:desig-prop-value designator :arm)))
    (is (equal '(:left :right) (desig:desig-prop-values designator :arm)))
    (is (null (desig:desig-prop-value designator :object)))
    (is (null (desig:desig-prop-value nil :type)))))

(test designators-have-the-type-they-were-made-with
  (is (eq :action (desig:designator-type (desig:make-designator :action '((:type :fetching))))))
  (is (eq :location (desig:designator-type (desig:make-designator :location '()))))
  (is (eq :object (desig:designator-type (desig:make-designator :objects '((:type :cup))))))
  (is (eq :motion (desig:designator-type (desig:make-designator :motion '((:type :looking))))))
  (is (typep (desig:make-designator :location '()) 'desig:location-designator)))

(test an-unknown-type-or-a-malformed-description-is-a-designator-error
  (signals desig:designator-error (desig:make-designator :thing '((:type :cup))))
  (signals desig:designator-error (desig:make-designator :object '(:type :cup)))
  (signals desig:designator-error (desig:make-designator :object '(("type" :cup)))))

(test update-designator-properties-replaces-by-key
  (is (equal '((:name :cup-1) (:type :cup))
             (desig:update-designator-properties '((:name :cup-1))
                                                 '((:type :cup) (:name :cup-2))))))

(test equated-designators-form-a-chain-from-first-to-current
  (let* ((first (desig:make-designator :object '((:type :cup))))
         (second (desig:make-designator :object '((:type :cup) (:name :cup-1))))
         (third (desig:make-designator :object '((:type :cup) (:name :cup-1)))))
    (is (eq second (desig:equate first second)))
    (desig:equate second third)
    (dolist (designator (list first second third))
      (is (eq first (desig:first-desig designator)))
      (is (eq third (desig:current-desig designator))))
    (is (eq second (desig:successor first)))
    (is (eq second (desig:parent third)))
    (is (equal (list first second third) (desig:equated-designators second)))
    (is (desig:desig-equal first third))
    (is (not (desig:desig-equal first (desig:make-designator :object '((:type :cup))))))
    (signals desig:designator-error (desig:equate third first))))

(test equating-to-an-older-designator-appends-after-the-youngest
  (let* ((first (desig:make-designator :object '((:type :cup))))
         (second (desig:make-designator :object '((:type :cup))))
         (third (desig:make-designator :object '((:type :cup)))))
    (desig:equate first second)
    (desig:equate first third)
    (is (equal (list first second third) (desig:equated-designators first)))))

(test equating-a-designator-with-ancestors-puts-them-first
  (let* ((ancestor (desig:make-designator :object '((:type :cup))))
         (designator (desig:make-designator :object '((:type :cup)) :parent ancestor))
         (other (desig:make-designator :object '((:type :cup)))))
    (desig:equate other designator)
    (is (equal (list ancestor other designator) (desig:equated-designators designator)))))

(test copy-designator-is-a-new-unequated-designator-with-updated-properties
  (let* ((original (desig:make-designator :location '((:on "CounterTop") (:for :cup-1))))
         (copy (desig:copy-designator original :new-description '((:for :milk-1)))))
    (is (typep copy 'desig:location-designator))
    (is (equal "CounterTop" (desig:desig-prop-value copy :on)))
    (is (eq :milk-1 (desig:desig-prop-value copy :for)))
    (is (not (desig:desig-equal original copy)))))

(test make-effective-designator-references-its-data-since-its-timestamp
  (let* ((parent (desig:make-designator :object '((:type :cup))))
         (effective (desig:make-effective-designator parent :data-object :the-cup :timestamp 4)))
    (is (desig:effective effective))
    (is (eql 4 (desig:timestamp effective)))
    (is (eq :the-cup (desig:designator-data effective)))
    (is (not (desig:effective parent)))
    (is (null (desig:newest-effective-designator parent)))
    (desig:equate parent effective)
    (is (eq effective (desig:newest-effective-designator parent)))))

(test designators-print-the-cram-way-and-refuse-to-print-readably
  (let ((designator (desig:make-designator :location '((:on "CounterTop") (:name "sink"))
                                           :quantifier :a)))
    (is (string= "#<A LOCATION (ON \"CounterTop\") (NAME \"sink\")>"
                 (princ-to-string designator)))
    (is (string= "#<AN ACTION (TYPE FETCHING) (OBJECT #<AN OBJECT (TYPE CUP)>)>"
                 (prin1-to-string
                  (desig:make-designator :action `((:type :fetching)
                                                   (:object ,(desig:make-designator
                                                              :object '((:type :cup))
                                                              :quantifier :an)))
                                         :quantifier :an))))
    (is (eq :refused (handler-case (let ((*print-readably* t)) (prin1-to-string designator))
                       (print-not-readable () :refused))))))
