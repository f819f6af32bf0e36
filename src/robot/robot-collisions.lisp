;;;; Whether the robot, as it stands, and the objects it carries collide with the rest of its world.

(in-package #:cram-xform.robot)

(defun floor-allowed-collisions ()
  "Allowed collisions letting any robot link touch the environments' floor links."
  (mapcar (lambda (link) (list t t link)) desig:*floor-links*))

(defun carried-objects (robot)
  "The objects the btr ROBOT carries: those attached to it (held in a gripper)
and, below them, those attached to those (standing on a held tray).  ROBOT
may be any btr object: for a tray, the objects standing on it."
  (let ((world (btr:world robot)))
    (labels ((below (object)
               (loop for name in (btr:attached-objects object)
                     for child = (btr:find-object name world)
                     collect child
                     append (below child))))
      (below robot))))

(defun carried-object-collisions (robot)
  "The collisions of the objects ROBOT carries with the objects of its world
other than ROBOT and what it carries, as lists (carried-object other-object)."
  (let* ((world (btr:world robot))
         (carried (carried-objects robot))
         (ours (cons robot carried)))
    (loop for object in carried
          append (loop for other in (btr:find-objects-in-contact world object :margin 0d0)
                       unless (member other ours)
                         collect (list object other)))))

(defun allowed-carried-collision-p (allowed-collisions carried other)
  "True when an entry (carried-name other-name) of ALLOWED-COLLISIONS, T in
either place matching anything, lets the carried object CARRIED touch OTHER.
Entries naming a robot link (a string) or an object's link are about the
robot's links, not about what it carries."
  (flet ((matches (pattern object)
           (or (eq pattern t) (eql pattern (btr:name object)))))
    (some (lambda (entry)
            (destructuring-bind (first second &optional (link t)) entry
              (and (eq link t) (not (stringp first))
                   (matches first carried) (matches second other))))
          allowed-collisions)))

(defun robot-world-collisions (robot &key (allowed-collisions (floor-allowed-collisions)))
  "What ROBOT and the objects it carries collide with, standing as it stands:
a list of descriptions (strings) of the objects and links hit, each once,
empty when nothing collides.  The robot's links may touch what
ALLOWED-COLLISIONS allows (by default the floor)."
  (let ((carried (carried-objects robot)))
    (remove-duplicates
     (append (loop for (nil object object-link)
                     in (btr:robot-collisions robot :allowed-collisions allowed-collisions
                                                    :world (btr:world robot))
                   unless (member object carried)
                     collect (format nil "~a~@[ ~a~]" (btr:name object) object-link))
             (loop for (object other) in (carried-object-collisions robot)
                   collect (format nil "~a (carrying ~a)" (btr:name other) (btr:name object))))
     :test #'string= :from-end t)))
