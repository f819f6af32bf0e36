;;;; The transporting plan: fetching the object, then delivering it.

(in-package #:cram-xform.plans)

(defun transport (?object ?location ?target ?arm)
  "Transport the object ?OBJECT (an object designator) from the location
?LOCATION to the location ?TARGET: perform fetching, then delivering, both
with ?ARM when given.  Each recovers from its own failures; what they give up
on goes up.  Returns ?OBJECT."
  (exe:perform (desig:an action (type fetching)
                         (object ?object) (location ?location)
                         (when ?arm (arm ?arm))))
  (exe:perform (desig:an action (type delivering)
                         (object ?object) (target ?target)
                         (when ?arm (arm ?arm))))
  ?object)
