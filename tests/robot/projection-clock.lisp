;;;; Tests of src/robot/projection-clock.lisp: the clock that projected motions advance.

(in-package #:cram-xform.robot.tests)

(def-suite projection-clock :in robot :description "The projection clock.")

(in-suite projection-clock)

(test the-language-reads-the-projection-clock-it-is-bound-to
  (let ((clock (robot:make-projection-clock :time 2d0)))
    (robot:with-projection-clock (clock)
      (is (= 2d0 (cpl:projection-time)))
      (robot:advance-projection-clock 1.5d0)
      (is (= 3.5d0 (cpl:projection-time)))
      (is (= 3.5d0 (robot:projection-clock-time clock))))
    (is (= 0d0 (cpl:projection-time)))))

(test a-clock-cannot-go-back
  (robot:with-projection-clock ()
    (signals error (robot:advance-projection-clock -1))
    (signals error (robot:advance-projection-clock :soon))
    (is (= 0d0 (cpl:projection-time)))))

(test motions-are-numbered-by-their-clock
  (with-projection (world)
    (go-to 0.4d0 0.5d0)
    (go-to 0.5d0 0.5d0)
    (is (= 2 (robot:projection-clock-motion-count robot:*current-projection-clock*)))
    (is (equal '(0 1) (mapcar (lambda (record) (robot:motion-record-property record :index))
                              (robot:task-tree-motion-records (current-tree)))))))
