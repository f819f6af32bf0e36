;;;; Location costmaps: a grid over the floor, the product of cost functions, sampled into poses.

(in-package #:cram-xform.designators)

;;; As CRAM's location costmaps: a grid of cells over the floor, each with a
;;; weight, the product of cost functions of the cell centre's x and y (a
;;; Gaussian around a target, a ring of suitable distances, the floor's
;;; occupancy, ...).  Sampling draws a cell with a probability proportional to
;;; its weight, then a point uniformly inside the cell.

(defstruct (costmap (:constructor %make-costmap (origin-x origin-y resolution width height weights)))
  "A grid of WIDTH x HEIGHT cells of RESOLUTION metres, the first cell's
corner at ORIGIN-X ORIGIN-Y, and the WEIGHTS of the cells (row-major by y,
then x).  The cumulative weights are computed when it is first sampled."
  (origin-x 0d0 :type double-float)
  (origin-y 0d0 :type double-float)
  (resolution 0.05d0 :type double-float)
  (width 0 :type fixnum)
  (height 0 :type fixnum)
  (weights nil :type (simple-array double-float (*)))
  (cumulative nil :type (or null (simple-array double-float (*)))))

(defun make-costmap (center-x center-y half-size &key (resolution 0.05d0))
  "A costmap of weight 1 everywhere over the square of HALF-SIZE metres
around CENTER-X CENTER-Y, with cells of RESOLUTION metres."
  (let* ((resolution (float resolution 1d0))
         (cells (max 1 (ceiling (* 2 half-size) resolution))))
    (%make-costmap (- (float center-x 1d0) (* 0.5d0 cells resolution))
                   (- (float center-y 1d0) (* 0.5d0 cells resolution))
                   resolution cells cells
                   (make-array (* cells cells) :element-type 'double-float :initial-element 1d0))))

(defun costmap-cell-center (costmap index)
  "The x and y of the centre of the cell INDEX of COSTMAP, as two values."
  (multiple-value-bind (row column) (floor index (costmap-width costmap))
    (let ((resolution (costmap-resolution costmap)))
      (values (+ (costmap-origin-x costmap) (* resolution (+ column 0.5d0)))
              (+ (costmap-origin-y costmap) (* resolution (+ row 0.5d0)))))))

(defun costmap-multiply (costmap cost-function)
  "Multiply each cell's weight of COSTMAP by COST-FUNCTION (a function of x
and y returning a non-negative real) at its centre.  Returns COSTMAP."
  (let ((weights (costmap-weights costmap)))
    (dotimes (index (length weights))
      (unless (zerop (aref weights index))
        (multiple-value-bind (x y) (costmap-cell-center costmap index)
          (setf (aref weights index)
                (* (aref weights index) (float (funcall cost-function x y) 1d0))))))
    (setf (costmap-cumulative costmap) nil)
    costmap))

(defun costmap-weight-at (costmap x y)
  "The weight of the cell of COSTMAP holding the point X Y, 0 outside the grid."
  (let ((column (floor (- x (costmap-origin-x costmap)) (costmap-resolution costmap)))
        (row (floor (- y (costmap-origin-y costmap)) (costmap-resolution costmap))))
    (if (and (< -1 column (costmap-width costmap)) (< -1 row (costmap-height costmap)))
        (aref (costmap-weights costmap) (+ column (* row (costmap-width costmap))))
        0d0)))

(defun costmap-total-weight (costmap)
  "The sum of COSTMAP's weights."
  (let ((cumulative (costmap-cumulative-weights costmap)))
    (if (plusp (length cumulative))
        (aref cumulative (1- (length cumulative)))
        0d0)))

(defun costmap-cumulative-weights (costmap)
  "The running sums of COSTMAP's weights, computed once."
  (or (costmap-cumulative costmap)
      (let* ((weights (costmap-weights costmap))
             (cumulative (make-array (length weights) :element-type 'double-float))
             (sum 0d0))
        (declare (type double-float sum))
        (dotimes (index (length weights))
          (incf sum (aref weights index))
          (setf (aref cumulative index) sum))
        (setf (costmap-cumulative costmap) cumulative))))

(defun costmap-sample (costmap)
  "A point drawn from COSTMAP (a cell by its weight, uniformly inside it),
from `*random-state*', as two values x and y; NIL when every weight is 0."
  (let* ((cumulative (costmap-cumulative-weights costmap))
         (total (costmap-total-weight costmap)))
    (when (plusp total)
      (let ((target (random total))
            (low 0)
            (high (1- (length cumulative))))
        ;; The first cell whose running sum exceeds TARGET.
        (loop while (< low high)
              do (let ((middle (floor (+ low high) 2)))
                   (if (> (aref cumulative middle) target)
                       (setf high middle)
                       (setf low (1+ middle)))))
        (multiple-value-bind (x y) (costmap-cell-center costmap low)
          (let ((half (* 0.5d0 (costmap-resolution costmap))))
            (values (+ x (- (random (* 2 half)) half))
                    (+ y (- (random (* 2 half)) half)))))))))

(defun costmap-samples (costmap pose-function)
  "The endless lazy list of poses sampled from COSTMAP, each POSE-FUNCTION
(a function of x and y) applied to a point drawn with `costmap-sample'; NIL
when every weight is 0."
  (when (plusp (costmap-total-weight costmap))
    (cut:lazy-list ()
      (multiple-value-bind (x y) (costmap-sample costmap)
        (cut:cont (funcall pose-function x y))))))

;;; Cost functions

(defun gaussian-cost-function (mean-x mean-y standard-deviation)
  "The cost function of a round Gaussian of STANDARD-DEVIATION around MEAN-X
MEAN-Y (1 at the mean)."
  (let ((mean-x (float mean-x 1d0))
        (mean-y (float mean-y 1d0))
        (factor (/ -1d0 (* 2 (expt (float standard-deviation 1d0) 2)))))
    (lambda (x y)
      (exp (* factor (+ (expt (- x mean-x) 2) (expt (- y mean-y) 2)))))))

(defun range-cost-function (center-x center-y minimum-distance maximum-distance)
  "The cost function of the ring around CENTER-X CENTER-Y: 1 from
MINIMUM-DISTANCE to MAXIMUM-DISTANCE, 0 elsewhere."
  (let ((center-x (float center-x 1d0))
        (center-y (float center-y 1d0))
        (minimum-squared (expt (float minimum-distance 1d0) 2))
        (maximum-squared (expt (float maximum-distance 1d0) 2)))
    (lambda (x y)
      (let ((distance-squared (+ (expt (- x center-x) 2) (expt (- y center-y) 2))))
        (if (<= minimum-squared distance-squared maximum-squared) 1d0 0d0)))))

(defun extent-rectangles (extents)
  "The floor rectangles of the axis-aligned boxes EXTENTS (lists min-x min-y
min-z max-x max-y max-z), as a double array min-x min-y max-x max-y each."
  (let ((rectangles (make-array (* 4 (length extents)) :element-type 'double-float)))
    (loop for (min-x min-y nil max-x max-y) in extents
          for start from 0 by 4
          do (setf (aref rectangles start) (float min-x 1d0)
                   (aref rectangles (+ start 1)) (float min-y 1d0)
                   (aref rectangles (+ start 2)) (float max-x 1d0)
                   (aref rectangles (+ start 3)) (float max-y 1d0)))
    rectangles))

(defun area-cost-function (extents)
  "The cost function of the floor area under the axis-aligned boxes EXTENTS:
1 there, 0 elsewhere."
  (let ((rectangles (extent-rectangles extents)))
    (lambda (x y)
      (declare (type double-float x y))
      (if (loop for start of-type fixnum from 0 below (length rectangles) by 4
                thereis (and (<= (aref rectangles start) x (aref rectangles (+ start 2)))
                             (<= (aref rectangles (+ start 1)) y (aref rectangles (+ start 3)))))
          1d0
          0d0))))

(defun occupancy-cost-function (extents radius)
  "The cost function of the floor's occupancy: 0 within RADIUS of the floor
area under any of the axis-aligned boxes EXTENTS (lists min-x min-y min-z
max-x max-y max-z), 1 elsewhere."
  (let ((rectangles (extent-rectangles extents))
        (radius-squared (expt (float radius 1d0) 2)))
    (lambda (x y)
      (declare (type double-float x y))
      (if (loop for start of-type fixnum from 0 below (length rectangles) by 4
                thereis (let ((dx (max 0d0 (- (aref rectangles start) x)
                                       (- x (aref rectangles (+ start 2)))))
                              (dy (max 0d0 (- (aref rectangles (+ start 1)) y)
                                       (- y (aref rectangles (+ start 3))))))
                          (<= (+ (* dx dx) (* dy dy)) radius-squared)))
          0d0
          1d0))))
