;;;; Designators in execution trace files: type, quantifier, properties, reference and the chain they were equated in.

(in-package #:cram-xform.designators)

;;; A designator is saved as
;;;   (:designator type quantifier description timestamp effective data parent)
;;; with DESCRIPTION's nested designators and poses, DATA (what it references:
;;; a pose, an object's data, a grounding) and PARENT (the designator it was
;;; equated to, or NIL) as trace values, so a saved chain loads as a chain:
;;; the loaded parent's successor is the loaded designator.  The designators
;;; a saved one was equated to later are saved only when something else in
;;; the trace refers to them.  Lazy streams of further solutions are not
;;; saved: a loaded designator keeps its reference but has no next solution.
;;; A grounding that holds its own designator (a plan called with the action
;;; designator) holds the marker :%this-designator in its place.

(defun replace-in-list (list old new)
  "LIST, a (plan-function . arguments) grounding, with the elements EQ to OLD replaced by NEW."
  (if (alexandria:proper-list-p list)
      (substitute new old list :test #'eq)
      list))

(defmethod cpl:encode-trace-object ((designator designator))
  (list :designator (designator-type designator) (quantifier designator) (description designator)
        (timestamp designator) (and (effective designator) t)
        (replace-in-list (designator-data designator) designator :%this-designator)
        (parent designator)))

(defmethod cpl:decode-trace-object ((type (eql :designator)) data)
  (destructuring-bind (designator-type quantifier description timestamp effective reference parent)
      data
    (let ((designator (make-instance (designator-class-name designator-type)
                                     :description description :quantifier quantifier
                                     :timestamp timestamp)))
      (setf (slot-value designator 'effective) effective
            (slot-value designator 'data) (replace-in-list reference :%this-designator designator))
      (when (designator-p parent)
        (setf (slot-value designator 'parent) parent
              (slot-value parent 'successor) designator))
      designator)))

(defmethod cpl:encode-trace-object ((data object-designator-data))
  (list :object-designator-data (object-identifier data) (object-type data) (object-pose data)))

(defmethod cpl:decode-trace-object ((type (eql :object-designator-data)) data)
  (destructuring-bind (name object-type pose) data
    (make-instance 'object-designator-data :name name :type object-type :pose pose)))
