;;;; Contacts and collisions between objects: contact-p, objects in contact, robot-versus-environment collisions.

(in-package #:cram-xform.world)

(defparameter *contact-margin* 0.001d0
  "How near (m) two bodies must come to count as touching.")

(defun touching-pairs (objects margin)
  "The (body . other) pairs of the bodies of OBJECTS touching bodies of other objects."
  (ffi:bodies-touching (all-body-handles objects) margin :skip-same-object t))

(defun contact-p (world object-1 object-2 &key (margin *contact-margin*))
  "True when OBJECT-1 and OBJECT-2 (objects or names) of WORLD touch or
penetrate each other (come nearer than MARGIN), as CRAM's btr:contact-p."
  (let* ((object-1 (find-object object-1 world))
         (object-2 (find-object object-2 world))
         (bodies-1 (object-bodies object-1))
         (bodies-2 (object-bodies object-2))
         (count (* (length bodies-1) (length bodies-2))))
    (when (plusp count)
      (let ((as (make-array count :element-type '(unsigned-byte 64)))
            (bs (make-array count :element-type '(unsigned-byte 64)))
            (i 0))
        (loop for a across bodies-1
              do (loop for b across bodies-2
                       do (setf (aref as i) a (aref bs i) b)
                          (incf i)))
        (find 1 (ffi:body-pairs-contact-test as bs margin))))))

(defun find-objects-in-contact (world object &key (margin *contact-margin*))
  "The other objects of WORLD that OBJECT (an object or a name) touches."
  (let ((object (find-object object world)))
    (remove-duplicates
     (loop for (nil . other) in (touching-pairs (list object) margin)
           for owner = (body-owner world other)
           when (and owner (not (eq owner object)))
             collect owner))))

(defun find-all-contacts (world &key (margin *contact-margin*))
  "Every pair of distinct objects of WORLD that touch, as lists (object-1 object-2)."
  (let ((pairs '()))
    (loop for (body . other) in (touching-pairs (objects world) margin)
          for a = (body-owner world body)
          for b = (body-owner world other)
          when (and a b (not (eq a b))
                    (not (find-if (lambda (pair) (and (member a pair) (member b pair))) pairs)))
            do (push (list a b) pairs))
    (nreverse pairs)))

(defun body-link-name (object body)
  "The name of the link of OBJECT whose body BODY is, or NIL when OBJECT has no links."
  (when (typep object 'robot-object)
    (let ((position (position body (object-bodies object))))
      (body-spec-name (nth position (body-specs object))))))

(defun allowed-collision-p (allowed-collisions robot-link object object-link)
  "True when an entry (robot-link object-name object-link) of ALLOWED-COLLISIONS
matches; T in an entry matches anything."
  (flet ((matches (pattern value)
           (or (eq pattern t) (equal pattern value))))
    (some (lambda (entry)
            (destructuring-bind (link name &optional (other-link t)) entry
              (and (matches link robot-link) (matches name (name object))
                   (matches other-link object-link))))
          allowed-collisions)))

(defun robot-collisions (robot &key allowed-collisions (margin 0d0) (world *current-bullet-world*))
  "The collisions of ROBOT's links with other objects of WORLD, as lists
(robot-link object object-link) (OBJECT-LINK NIL for objects without links),
leaving out those that ALLOWED-COLLISIONS, a list of (robot-link object-name
object-link) with T for any, allows."
  (let ((robot (find-object robot world))
        (collisions '()))
    (loop for (body . other) in (touching-pairs (list robot) margin)
          for owner = (body-owner world other)
          for link = (body-link-name robot body)
          for other-link = (and owner (body-link-name owner other))
          when (and owner (not (eq owner robot))
                    (not (allowed-collision-p allowed-collisions link owner other-link)))
            do (pushnew (list link owner other-link) collisions :test #'equal))
    (nreverse collisions)))

(defun robot-attached-objects (robot)
  "Every object following ROBOT, directly or through other attached objects."
  (let ((world (world robot)))
    (labels ((collect (object)
               (loop for name in (attached-objects object)
                     for child = (find-object name world)
                     collect child
                     append (collect child))))
      (collect robot))))

(defun robot-colliding-objects-without-attached (robot &key allowed-collisions (margin 0d0)
                                                            (world *current-bullet-world*))
  "The objects of WORLD that ROBOT's links collide with, leaving out the objects
attached to ROBOT and the collisions ALLOWED-COLLISIONS allows (see
`robot-collisions'), as CRAM's function of that name."
  (let* ((robot (find-object robot world))
         (attached (robot-attached-objects robot)))
    (remove-duplicates
     (loop for (nil object) in (robot-collisions robot :allowed-collisions allowed-collisions
                                                       :margin margin :world world)
           unless (member object attached)
             collect object))))
