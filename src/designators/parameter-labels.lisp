;;;; Short labels of designators and poses in task tree pictures and outlines: "transporting cup", "navigating".

(in-package #:cram-xform.designators)

(defun label-word (value)
  "VALUE as a word of a label: keywords and symbols lower case, strings as they are."
  (typecase value
    (null nil)
    (symbol (string-downcase (symbol-name value)))
    (string value)
    (t (cpl:parameter-label value))))

(defun object-label (value)
  "The word for the object VALUE (an object designator, a name) in a label:
its type, else its name."
  (if (typep value 'object-designator)
      (let ((current (current-desig value)))
        (label-word (or (desig-prop-value current :type) (desig-prop-value current :name)
                        (object-designator-name current))))
      (label-word value)))

(defmethod cpl:parameter-label ((designator action-designator))
  (format nil "~a~@[ ~a~]"
          (or (label-word (desig-prop-value designator :type)) "action")
          (let ((object (desig-prop-value designator :object)))
            (and object (object-label object)))))

(defmethod cpl:parameter-label ((designator motion-designator))
  (or (label-word (desig-prop-value designator :type)) "motion"))

(defmethod cpl:parameter-label ((designator object-designator))
  (or (object-label designator) "object"))

(defmethod cpl:parameter-label ((designator location-designator))
  (let ((property (first (description designator))))
    (if property
        (format nil "location ~a~@[ ~a~]" (label-word (first property))
                (let ((value (second property)))
                  (typecase value
                    (object-designator (object-label value))
                    (designator (label-word (designator-type value)))
                    (cl-tf:pose nil)
                    (t (label-word value)))))
        "location")))

(defmethod cpl:parameter-label ((pose cl-tf:pose))
  (let ((origin (cl-tf:origin pose)))
    (format nil "pose (~,2f ~,2f ~,2f)" (cl-tf:x origin) (cl-tf:y origin) (cl-tf:z origin))))
