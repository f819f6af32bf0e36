;;;; URDF descriptions: a URDF file or string parsed by bullet-wrapper, read into Lisp structures.

(in-package #:cram-xform.ffi)

;;; Poses in a description are lists of 7 double floats, x y z qx qy qz qw
;;; (the C API's layout and cl-tf's `list->pose'), relative to the parent frame
;;; as in the URDF.

(define-condition urdf-error (bullet-wrapper-error)
  ((file :initarg :file :reader urdf-error-file
         :documentation "The URDF file (or the name given to a URDF string)."))
  (:report (lambda (condition stream)
             (let ((file (urdf-error-file condition))
                   (message (bullet-wrapper-error-message condition)))
               (if (search file message)
                   (write-string message stream)
                   (format stream "URDF ~a: ~a" file message)))))
  (:documentation "A URDF could not be loaded; the message says why."))

(define-condition urdf-parse-error (urdf-error)
  ((parser-message :initarg :parser-message :reader urdf-parse-error-parser-message
                   :documentation "What urdfdom said, as it logged it."))
  (:report (lambda (condition stream)
             (format stream "URDF ~a does not parse: ~a" (urdf-error-file condition)
                     (urdf-parse-error-parser-message condition))))
  (:documentation "urdfdom refused the URDF (malformed XML, a missing attribute,
an unknown link ...); the message is urdfdom's own."))

(define-condition urdf-missing-meshes-error (urdf-error)
  ((missing-meshes :initarg :missing-meshes :reader urdf-missing-meshes-error-missing-meshes
                   :documentation "Every missing mesh, as `urdf-missing-mesh' structures."))
  (:report (lambda (condition stream)
             (let ((missing (urdf-missing-meshes-error-missing-meshes condition)))
               (format stream "URDF ~a: ~d mesh file~:p ~a missing:~{~%  ~a~}"
                       (urdf-error-file condition) (length missing)
                       (if (= 1 (length missing)) "is" "are")
                       (mapcar #'describe-missing-mesh missing)))))
  (:documentation "The URDF names mesh files that are not there, and the caller
did not ask for them to be replaced."))

(defstruct (urdf-geometry (:constructor %make-urdf-geometry))
  "One visual or collision geometry of a link."
  (type :box :type (member :box :cylinder :sphere :mesh))
  (origin '(0d0 0d0 0d0 0d0 0d0 0d0 1d0) :type list)
  ;; :box x y z edge lengths; :cylinder radius length; :sphere radius.
  (size '() :type list)
  (mesh-file nil :type (or null string))
  (mesh-uri nil :type (or null string))
  (mesh-scale '(1d0 1d0 1d0) :type list)
  (mesh-found-p t)
  (replaced-p nil)
  (color nil :type list)
  (material nil :type (or null string))
  (name nil :type (or null string)))

(setf (documentation 'urdf-geometry-type 'function)
      "The geometry's type: :box, :cylinder, :sphere or :mesh."
      (documentation 'urdf-geometry-origin 'function)
      "The geometry's pose in its link's frame, a list x y z qx qy qz qw."
      (documentation 'urdf-geometry-size 'function)
      "A box's (x y z) edge lengths, a cylinder's (radius length), a sphere's
(radius); NIL for a mesh."
      (documentation 'urdf-geometry-mesh-file 'function)
      "A mesh's resolved absolute file name (NIL for primitives)."
      (documentation 'urdf-geometry-mesh-uri 'function)
      "A mesh's file name as the URDF wrote it; for a replaced mesh, the missing one."
      (documentation 'urdf-geometry-mesh-scale 'function)
      "A mesh's scale, a list of three factors."
      (documentation 'urdf-geometry-mesh-found-p 'function)
      "False for a mesh whose file was not found (loaded with :missing-meshes :keep)."
      (documentation 'urdf-geometry-replaced-p 'function)
      "True when this is a bounding primitive standing in for a missing mesh."
      (documentation 'urdf-geometry-color 'function)
      "A visual's material colour (r g b a), or NIL."
      (documentation 'urdf-geometry-material 'function)
      "A visual's material name, or NIL."
      (documentation 'urdf-geometry-name 'function)
      "The visual's or collision's name attribute, or NIL.")

(defstruct (urdf-link (:constructor %make-urdf-link))
  "One link: its geometries and inertial; INDEX is its place in the description
and in forward kinematics' link poses."
  (name "" :type string)
  (index 0 :type fixnum)
  (parent-joint nil :type (or null fixnum))
  (child-joints '() :type list)
  (visuals '() :type list)
  (collisions '() :type list)
  (mass 0d0 :type double-float)
  (inertial-origin '(0d0 0d0 0d0 0d0 0d0 0d0 1d0) :type list)
  (inertia '(0d0 0d0 0d0 0d0 0d0 0d0) :type list))

(setf (documentation 'urdf-link-name 'function) "The link's name."
      (documentation 'urdf-link-index 'function)
      "The link's index: 0 for the root, parents before children."
      (documentation 'urdf-link-parent-joint 'function)
      "The index of the link's parent joint, NIL for the root."
      (documentation 'urdf-link-child-joints 'function)
      "The indices of the joints whose parent is this link."
      (documentation 'urdf-link-visuals 'function) "The link's visual `urdf-geometry's."
      (documentation 'urdf-link-collisions 'function) "The link's collision `urdf-geometry's."
      (documentation 'urdf-link-mass 'function) "The link's mass in kg (0 without an inertial)."
      (documentation 'urdf-link-inertial-origin 'function)
      "The inertial frame's pose in the link's frame."
      (documentation 'urdf-link-inertia 'function)
      "The inertia (ixx ixy ixz iyy iyz izz) about the inertial origin.")

(defstruct (urdf-joint (:constructor %make-urdf-joint))
  "One joint; INDEX is its place in the description (joint i is link i+1's parent)."
  (name "" :type string)
  (index 0 :type fixnum)
  (type :fixed :type (member :fixed :revolute :continuous :prismatic :floating :planar))
  (parent-link 0 :type fixnum)
  (child-link 0 :type fixnum)
  (origin '(0d0 0d0 0d0 0d0 0d0 0d0 1d0) :type list)
  (axis '(1d0 0d0 0d0) :type list)
  (limits-p nil)
  (lower 0d0 :type double-float)
  (upper 0d0 :type double-float)
  (effort 0d0 :type double-float)
  (velocity 0d0 :type double-float)
  (mimic-joint nil :type (or null fixnum))
  (mimic-multiplier 0d0 :type double-float)
  (mimic-offset 0d0 :type double-float))

(setf (documentation 'urdf-joint-name 'function) "The joint's name."
      (documentation 'urdf-joint-index 'function) "The joint's index; its child is link INDEX+1."
      (documentation 'urdf-joint-type 'function)
      "The joint's type: :fixed, :revolute, :continuous, :prismatic, :floating or :planar."
      (documentation 'urdf-joint-parent-link 'function) "The parent link's index."
      (documentation 'urdf-joint-child-link 'function) "The child link's index."
      (documentation 'urdf-joint-origin 'function)
      "The joint frame's pose in the parent link's frame."
      (documentation 'urdf-joint-axis 'function) "The unit axis (x y z) in the joint frame."
      (documentation 'urdf-joint-limits-p 'function)
      "True for revolute and prismatic joints, whose LOWER and UPPER hold."
      (documentation 'urdf-joint-lower 'function) "The lower limit (rad or m)."
      (documentation 'urdf-joint-upper 'function) "The upper limit (rad or m)."
      (documentation 'urdf-joint-effort 'function) "The effort limit (0 when absent)."
      (documentation 'urdf-joint-velocity 'function) "The velocity limit (0 when absent)."
      (documentation 'urdf-joint-mimic-joint 'function)
      "The index of the joint this one mimics, or NIL."
      (documentation 'urdf-joint-mimic-multiplier 'function)
      "A mimic joint's position is MULTIPLIER * the mimicked position + OFFSET."
      (documentation 'urdf-joint-mimic-offset 'function)
      "A mimic joint's position is MULTIPLIER * the mimicked position + OFFSET.")

(defstruct (urdf-missing-mesh (:constructor %make-urdf-missing-mesh))
  "A mesh file a URDF names that was not found."
  (uri "" :type string)
  (looked-for '() :type list)
  (link "" :type string)
  (kind :visual :type (member :visual :collision))
  (index 0 :type fixnum))

(setf (documentation 'urdf-missing-mesh-uri 'function) "The file name as the URDF wrote it."
      (documentation 'urdf-missing-mesh-looked-for 'function)
      "The paths tried, in order, as strings."
      (documentation 'urdf-missing-mesh-link 'function) "The name of the link naming it."
      (documentation 'urdf-missing-mesh-kind 'function) ":visual or :collision."
      (documentation 'urdf-missing-mesh-index 'function)
      "The geometry's index among the link's visuals or collisions.")

(defstruct (urdf-description (:constructor %make-urdf-description))
  "A whole URDF: its links and joints in index order, and the kinematic model
that computes their poses."
  (name "" :type string)
  (source "" :type string)
  (links #() :type simple-vector)
  (joints #() :type simple-vector)
  (missing-meshes '() :type list)
  (link-table (make-hash-table :test #'equal) :type hash-table)
  (joint-table (make-hash-table :test #'equal) :type hash-table)
  (kinematic-model nil))

(setf (documentation 'urdf-description-name 'function) "The robot element's name."
      (documentation 'urdf-description-source 'function)
      "The file the URDF came from, or the name given to a string."
      (documentation 'urdf-description-links 'function)
      "The `urdf-link's, a vector in index order (the root first)."
      (documentation 'urdf-description-joints 'function)
      "The `urdf-joint's, a vector in index order."
      (documentation 'urdf-description-missing-meshes 'function)
      "The `urdf-missing-mesh'es of a URDF loaded with :replace or :keep."
      (documentation 'urdf-description-kinematic-model 'function)
      "The `kinematic-model' of this URDF.")

(setf (documentation 'urdf-error-file 'function)
      "The URDF file (or the name of the URDF string) the `urdf-error' is about."
      (documentation 'urdf-parse-error-parser-message 'function)
      "What urdfdom logged about the URDF it refused."
      (documentation 'urdf-missing-meshes-error-missing-meshes 'function)
      "The `urdf-missing-mesh'es the URDF names that are not there."
      (documentation 'urdf-description-p 'function) "True for a `urdf-description'."
      (documentation 'urdf-link-p 'function) "True for a `urdf-link'."
      (documentation 'urdf-joint-p 'function) "True for a `urdf-joint'."
      (documentation 'urdf-geometry-p 'function) "True for a `urdf-geometry'."
      (documentation 'urdf-missing-mesh-p 'function) "True for a `urdf-missing-mesh'.")

(defun describe-missing-mesh (missing)
  "One line saying which mesh MISSING is and where it was looked for."
  (format nil "~a (link ~a, ~(~a~)), looked for ~{~a~^, ~}"
          (urdf-missing-mesh-uri missing) (urdf-missing-mesh-link missing)
          (urdf-missing-mesh-kind missing) (urdf-missing-mesh-looked-for missing)))

(defun double-array-list (pointer count)
  "The COUNT doubles at POINTER, as a list."
  (loop for i below count collect (cffi:mem-aref pointer :double i)))

(defun split-colon-list (string)
  "The non-empty parts of STRING between colons."
  (loop with start = 0
        for end = (position #\: string :start start)
        for part = (subseq string start end)
        when (plusp (length part)) collect part
        while end
        do (setf start (1+ end))))

(defun search-path-string (search-path)
  "SEARCH-PATH, a list of directories (pathnames or strings), as the C API's
colon-separated string."
  (format nil "~{~a~^:~}"
          (mapcar (lambda (directory)
                    (let ((name (namestring directory)))
                      (when (find #\: name)
                        (error "The search path directory ~s contains a colon." name))
                      name))
                  search-path)))

(defun mesh-policy-code (missing-meshes)
  "The C API's mesh policy for the :missing-meshes argument MISSING-MESHES."
  (ecase missing-meshes
    ((:error :keep) 2)
    (:replace 1)))

(defun read-geometry (handle link collision index)
  "Geometry INDEX of link LINK of the URDF model HANDLE."
  (cffi:with-foreign-object (info '(:struct urdf-geometry-info))
    (check-status (%urdf-link-geometry handle link (if collision 1 0) index info))
    (flet ((slot (name) (cffi:foreign-slot-value info '(:struct urdf-geometry-info) name))
           (doubles (name count)
             (double-array-list (cffi:foreign-slot-pointer info '(:struct urdf-geometry-info) name)
                                count)))
      (let* ((type (ecase (slot 'type) (0 :box) (1 :cylinder) (2 :sphere) (3 :mesh)))
             (size (doubles 'size 3))
             (mesh-uri (slot 'mesh-uri)))
        (%make-urdf-geometry
         :type type
         :origin (doubles 'origin 7)
         :size (ecase type (:box size) (:cylinder (subseq size 0 2)) (:sphere (subseq size 0 1))
                 (:mesh '()))
         :mesh-file (and (eq type :mesh) (slot 'mesh-file))
         :mesh-uri (and (plusp (length mesh-uri)) mesh-uri)
         :mesh-scale (doubles 'mesh-scale 3)
         :mesh-found-p (= 1 (slot 'mesh-found))
         :replaced-p (= 1 (slot 'replaced))
         :color (and (= 1 (slot 'has-color)) (doubles 'color 4))
         :material (let ((material (slot 'material))) (and (plusp (length material)) material))
         :name (let ((name (slot 'name))) (and (plusp (length name)) name)))))))

(defun read-link (handle index)
  "Link INDEX of the URDF model HANDLE, without its child joints."
  (cffi:with-foreign-object (info '(:struct urdf-link-info))
    (check-status (%urdf-link handle index info))
    (flet ((slot (name) (cffi:foreign-slot-value info '(:struct urdf-link-info) name))
           (doubles (name count)
             (double-array-list (cffi:foreign-slot-pointer info '(:struct urdf-link-info) name)
                                count)))
      (let ((parent (slot 'parent-joint)))
        (%make-urdf-link
         :name (slot 'name)
         :index index
         :parent-joint (and (>= parent 0) parent)
         :visuals (loop for i below (slot 'visual-count) collect (read-geometry handle index nil i))
         :collisions (loop for i below (slot 'collision-count)
                           collect (read-geometry handle index t i))
         :mass (slot 'mass)
         :inertial-origin (doubles 'inertial-origin 7)
         :inertia (doubles 'inertia 6))))))

(defun read-joint (handle index)
  "Joint INDEX of the URDF model HANDLE."
  (cffi:with-foreign-object (info '(:struct urdf-joint-info))
    (check-status (%urdf-joint handle index info))
    (flet ((slot (name) (cffi:foreign-slot-value info '(:struct urdf-joint-info) name))
           (doubles (name count)
             (double-array-list (cffi:foreign-slot-pointer info '(:struct urdf-joint-info) name)
                                count)))
      (let ((mimic (slot 'mimic-joint)))
        (%make-urdf-joint
         :name (slot 'name)
         :index index
         :type (ecase (slot 'type)
                 (0 :fixed) (1 :revolute) (2 :continuous) (3 :prismatic) (4 :floating) (5 :planar))
         :parent-link (slot 'parent-link)
         :child-link (slot 'child-link)
         :origin (doubles 'origin 7)
         :axis (doubles 'axis 3)
         :limits-p (= 1 (slot 'has-limits))
         :lower (slot 'lower)
         :upper (slot 'upper)
         :effort (slot 'effort)
         :velocity (slot 'velocity)
         :mimic-joint (and (>= mimic 0) mimic)
         :mimic-multiplier (slot 'mimic-multiplier)
         :mimic-offset (slot 'mimic-offset))))))

(defun read-missing-mesh (handle index links)
  "Missing mesh INDEX of the URDF model HANDLE, whose links are LINKS."
  (cffi:with-foreign-object (info '(:struct urdf-missing-mesh-info))
    (check-status (%urdf-missing-mesh handle index info))
    (flet ((slot (name) (cffi:foreign-slot-value info '(:struct urdf-missing-mesh-info) name)))
      (%make-urdf-missing-mesh
       :uri (slot 'uri)
       :looked-for (split-colon-list (slot 'looked-for))
       :link (urdf-link-name (svref links (slot 'link)))
       :kind (if (= 1 (slot 'collision)) :collision :visual)
       :index (slot 'index)))))

(defun read-urdf-model (handle)
  "The `urdf-description' of the live URDF model HANDLE, with a kinematic model."
  (cffi:with-foreign-objects ((link-count :int32) (joint-count :int32) (missing-count :int32)
                              (name :pointer))
    (check-status (%urdf-counts handle link-count joint-count missing-count))
    (let* ((links (coerce (loop for i below (cffi:mem-ref link-count :int32)
                                collect (read-link handle i))
                          'simple-vector))
           (joints (coerce (loop for i below (cffi:mem-ref joint-count :int32)
                                 collect (read-joint handle i))
                           'simple-vector))
           (description
             (%make-urdf-description
              :name (progn (check-status (%urdf-name handle name))
                           (cffi:foreign-string-to-lisp (cffi:mem-ref name :pointer)))
              :source (progn (check-status (%urdf-source handle name))
                             (cffi:foreign-string-to-lisp (cffi:mem-ref name :pointer)))
              :links links
              :joints joints
              :missing-meshes (loop for i below (cffi:mem-ref missing-count :int32)
                                    collect (read-missing-mesh handle i links)))))
      (loop for joint across joints
            do (push (urdf-joint-index joint)
                     (urdf-link-child-joints (svref links (urdf-joint-parent-link joint))))
               (setf (gethash (urdf-joint-name joint) (urdf-description-joint-table description))
                     joint))
      (loop for link across links
            do (setf (urdf-link-child-joints link) (nreverse (urdf-link-child-joints link))
                     (gethash (urdf-link-name link) (urdf-description-link-table description))
                     link))
      (setf (urdf-description-kinematic-model description)
            (make-kinematic-model-of-urdf handle (map 'simple-vector #'urdf-link-name links)))
      description)))

(defun call-loading-urdf (source load)
  "Call LOAD, a function of a pointer to a handle that calls a cxb_urdf_load
function, and return the description of the model it loaded; failures become
`urdf-error's naming SOURCE."
  (cffi:with-foreign-object (out-model :uint64)
    (handler-case (funcall load out-model)
      (bullet-wrapper-error (condition)
        (let ((status (bullet-wrapper-error-status condition))
              (message (bullet-wrapper-error-message condition)))
          (if (eq status :cxb-parse-error)
              (error 'urdf-parse-error
                     :status status :function (bullet-wrapper-error-function condition)
                     :message message :file source
                     :parser-message (let ((colon (search "does not parse: " message)))
                                       (if colon (subseq message (+ colon 16)) message)))
              (error 'urdf-error
                     :status status :function (bullet-wrapper-error-function condition)
                     :message message :file source)))))
    (let ((handle (cffi:mem-ref out-model :uint64)))
      (unwind-protect (read-urdf-model handle)
        (check-status (%urdf-destroy handle))))))

(defun check-missing-meshes (description missing-meshes)
  "Signal `urdf-missing-meshes-error' when DESCRIPTION has missing meshes and
MISSING-MESHES is :error; else return DESCRIPTION."
  (let ((missing (urdf-description-missing-meshes description)))
    (when (and missing (eq missing-meshes :error))
      (error 'urdf-missing-meshes-error
             :status :cxb-file-error :function 'load-urdf
             :message (format nil "~d mesh file~:p missing" (length missing))
             :file (urdf-description-source description)
             :missing-meshes missing))
    description))

(defun load-urdf (pathname &key search-path (missing-meshes :error))
  "Parse the URDF file PATHNAME with urdfdom into a `urdf-description'.
Mesh names are resolved as bullet-wrapper's header says: package:// names
through the directories of SEARCH-PATH (a list of directories) and the URDF's
ancestors, relative names against the URDF's directory and then SEARCH-PATH.
MISSING-MESHES says what a mesh that is not found does: :error signals one
`urdf-missing-meshes-error' listing them all; :replace puts a bounding primitive
in its place; :keep leaves it with `urdf-geometry-mesh-found-p' false.  A file
that does not parse signals `urdf-parse-error' with urdfdom's message."
  (let ((path (namestring (merge-pathnames pathname))))
    (check-missing-meshes
     (call-loading-urdf path (lambda (out-model)
                               (check-status
                                (%urdf-load-file path (search-path-string search-path)
                                                 (mesh-policy-code missing-meshes) out-model))))
     missing-meshes)))

(defun load-urdf-from-string (xml &key (name "<string>") base-directory search-path
                                    (missing-meshes :error))
  "Parse the URDF text XML like `load-urdf'; NAME names it in conditions and
BASE-DIRECTORY (default: the current directory) stands in for its directory."
  (check-missing-meshes
   (call-loading-urdf name (lambda (out-model)
                             (check-status
                              (%urdf-load-string xml name
                                                 (if base-directory
                                                     (namestring base-directory)
                                                     "")
                                                 (search-path-string search-path)
                                                 (mesh-policy-code missing-meshes) out-model))))
   missing-meshes))

(defun find-urdf-link (description name)
  "The `urdf-link' of DESCRIPTION called NAME; an error names both when there is none."
  (or (gethash name (urdf-description-link-table description))
      (error 'urdf-error :status :cxb-not-found :function 'find-urdf-link
                         :file (urdf-description-source description)
                         :message (format nil "no link named ~s" name))))

(defun find-urdf-joint (description name)
  "The `urdf-joint' of DESCRIPTION called NAME; an error names both when there is none."
  (or (gethash name (urdf-description-joint-table description))
      (error 'urdf-error :status :cxb-not-found :function 'find-urdf-joint
                         :file (urdf-description-source description)
                         :message (format nil "no joint named ~s" name))))
