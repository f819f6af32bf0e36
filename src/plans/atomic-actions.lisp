;;;; The plans of the atomic actions: navigating, looking, detecting and parking the arms, each performing the robot's motions.

(in-package #:cram-xform.plans)

(defparameter *navigation-retries* 10
  "How many other base poses navigating tries when the robot cannot stand at one.")

(defparameter *back-off-offsets*
  '((-0.25d0 0d0) (-0.2d0 0.2d0) (-0.2d0 -0.2d0) (0d0 0.4d0) (0d0 -0.4d0)
    (-0.3d0 0.4d0) (-0.3d0 -0.4d0) (-0.5d0 0d0))
  "Where the base may move, as (x y) in its own frame (m), when the arms
cannot park where it stands: back, back and to either side, to either side.")

(defparameter *detection-retries* 1
  "How many more times detecting looks when perception saw nothing: perception
may miss an object it sees (cram-xform.robot's miss probability).")

(defparameter *carrying-surfaces*
  (list cram-xform.robot:*sink-counter-top* cram-xform.robot:*kitchen-island-surface*)
  "The kitchen's surfaces (link names) the robot goes up to with what it holds.")

(defparameter *carrying-clearance* 0.05d0
  "How far (m) above the highest of `*carrying-surfaces*' the lowest point of
what the robot holds goes when it lifts it to carry it.")

(defun carrying-torso-height (robot)
  "The torso height at which what ROBOT holds (and what stands on that) has
its lowest point `*carrying-clearance*' above the highest of
`*carrying-surfaces*': the torso's height now when it is that high already,
never more than the torso's upper limit; NIL when ROBOT holds nothing."
  (let ((carried (cram-xform.robot:carried-objects robot)))
    (when carried
      (let ((torso (btr:joint-state robot cram-xform.robot:*torso-joint*))
            (lowest (reduce #'min carried :key (lambda (object) (cl-tf:z (btr:aabb object)))))
            (wanted (+ *carrying-clearance*
                       (reduce #'max *carrying-surfaces* :key #'cram-xform.robot:surface-top-height))))
        (min (nth-value 1 (cram-xform.robot:torso-limits))
             (+ torso (max 0d0 (- wanted lowest))))))))

(defun lift-carried-objects ()
  "Raise the torso to the `carrying-torso-height' when what the robot holds
hangs lower.  True when the torso rose; NIL when it need not, or cannot where
the robot stands."
  (let* ((robot (plan-robot))
         (?height (carrying-torso-height robot)))
    (when (and ?height (> ?height (+ (btr:joint-state robot cram-xform.robot:*torso-joint*) 1d-6)))
      (handler-case
          (progn (exe:perform (desig:a motion (type moving-torso) (joint-angle ?height)))
                 t)
        (common-fail:manipulation-goal-not-reached () nil)))))

(defun navigate (?location)
  "Drive the base to the pose the location designator ?LOCATION designates.
When the robot cannot stand there (it would collide), try the location's next
solution, up to `*navigation-retries*' times.  When the last one fails
because what the robot holds would collide, and that hangs lower than the
robot carries things over the counters, lift it (see
`lift-carried-objects') and try as many times again: held low, an object
that reaches out in front of the base (a tray by its rim) runs into the
counter at every pose near it.  Then the navigation failure goes up."
  (cpl:with-retry-counters ((pose-retries *navigation-retries*))
    (cpl:with-failure-handling
        ((common-fail:navigation-pose-unreachable (failure)
           (cpl:do-retry pose-retries
             (let ((next (next-location-solution ?location)))
               (when next
                 (setf ?location next)
                 (cpl:retry))))
           ;; Only once the poses ran out: the torso is slow, and at most
           ;; poses an object held in the way is cleared by the next one.
           (let ((pose (common-fail:failure-pose failure)))
             (when (and pose
                        (cram-xform.robot:carried-objects-collide-at-p (plan-robot) pose)
                        (lift-carried-objects))
               (cpl:reset-counter pose-retries)
               (cpl:retry)))))
      (let ((?pose (desig:reference ?location)))
        (exe:perform (desig:a motion (type going) (pose ?pose)))))))

(defparameter *looking-target-kinds* '(:target :pose :object :frame :direction)
  "The properties a looking action may name its target by, as the looking motion takes them.")

(defun look (kind ?target)
  "Turn the head to look at ?TARGET, given as KIND (one of
`*looking-target-kinds*': a location designator, a pose, an object
designator, a link name or the direction :forward).  A head that cannot turn
there fails with the looking failure: only the caller can move the base to a
better place, so the failure goes up."
  (unless (member kind *looking-target-kinds*)
    (cpl:fail 'common-fail:designator-error
              :description (format nil "A looking action names its target by one of ~{~(~s~)~^, ~}, not ~s"
                                   *looking-target-kinds* kind)))
  (exe:perform (desig:make-designator :motion `((:type :looking) (,kind ,?target)))))

(defun detect (?object)
  "Detect the object the object designator ?OBJECT describes in the camera's
view; returns its designator, resolved to what perception saw.  When
perception sees nothing, look again up to `*detection-retries*' times; then
object-not-found goes up."
  (cpl:with-retry-counters ((detection-retries *detection-retries*))
    (cpl:with-failure-handling
        ((common-fail:object-not-found (failure)
           (declare (ignore failure))
           (cpl:do-retry detection-retries
             (cpl:retry))))
      (exe:perform (desig:a motion (type detecting) (object ?object))))))

(defun park-arms (arms)
  "Bring ARMS (a list of :left and :right; NIL for both) into the parked pose,
objects they hold included; arms parked already stay as they are.  When the
robot would collide with them all parked, park them one at a time; fail with
manipulation-goal-not-reached when one cannot park, the others parked."
  (let* ((robot (plan-robot))
         (arms (remove-if (lambda (arm) (arm-parked-p arm robot))
                          (or arms cram-xform.robot:*arms*))))
    (flet ((park (arms)
             (let ((?left (and (member :left arms) :park))
                   (?right (and (member :right arms) :park)))
               (exe:perform (desig:a motion (type moving-arm-joints)
                                     (when ?left (left-joint-states ?left))
                                     (when ?right (right-joint-states ?right)))))))
      (when arms
        (cpl:with-failure-handling
            ((common-fail:manipulation-goal-not-reached ()
               (when (rest arms)
                 (let ((failures (loop for arm in arms
                                       for failure = (handler-case (progn (park (list arm)) nil)
                                                       (common-fail:manipulation-goal-not-reached (failure)
                                                         failure))
                                       when failure collect failure)))
                   (if failures
                       (cpl:fail (first failures))
                       (return arms))))))
          (park arms)))
      arms)))

(defun back-off-pose (start offset)
  "The base goal in the map OFFSET (a list x y, m, in the frame of the base
pose START) away from START."
  (pose-in-map (cl-tf:transform-pose (cl-tf:pose->transform start)
                                     (cl-tf:make-pose (cl-tf:make-3d-vector (first offset) (second offset) 0)
                                                      (cl-tf:make-identity-rotation)))))

(defun park-arms-backing-off (&optional ?arms)
  "Park ?ARMS (NIL: both) as the plans do after picking up or putting down.
When an object in a gripper would collide parked where the robot stands (a
box lifted off a fridge shelf, a hand near a wall), move the base to one of
`*back-off-offsets*' from where it stood after the other and park there;
when none helps, move on with the arms as they are (navigating checks the
robot where it goes).  Returns the arms parked, or NIL."
  (let* ((start (btr:pose (plan-robot)))
         (goals (mapcar (lambda (offset) (back-off-pose start offset)) *back-off-offsets*)))
    (cpl:with-failure-handling
        (((or common-fail:manipulation-goal-not-reached common-fail:navigation-failure) ()
          (loop while goals
                do (let ((?back (pop goals)))
                     (handler-case
                         (progn (exe:perform (desig:a motion (type going) (pose ?back)))
                                (cpl:retry))
                       (common-fail:navigation-failure () nil))))
          (return nil)))
      (exe:perform (desig:an action (type parking-arms) (arms ?arms))))))
