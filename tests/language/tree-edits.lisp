;;;; Tests of structural edits (insert, remove, move) and of running an edited tree or subtree.

(in-package #:cram-xform.language.tests)

(in-suite language)

(cpl:def-cram-function transport (object)
  (exe:perform (action :fetching object))
  (exe:perform (action :delivering object)))

(cpl:def-top-level-cram-function transport-all (objects)
  (dolist (object objects)
    (transport object)))

(defun node-actions (nodes)
  "The (type object) of the action each perform goal node of NODES performed."
  (mapcar (lambda (node)
            (let ((action (exe:perform-node-designator node)))
              (list (test-action-type action) (test-action-object action))))
          nodes))

(defun tree-actions (name)
  "The actions of the perform nodes of NAME's tree reached by the latest run, in tree order."
  (node-actions (perform-nodes (cpl:get-top-level-task-tree name))))

(defun consistent-tree-p (tree)
  "True when every node of TREE is its parent's child, is found by its path,
and no two nodes share a path."
  (let ((nodes (rest (cpl:flatten-task-tree tree))))
    (and (every (lambda (node)
                  (and (member node (cpl:task-tree-node-children (cpl:task-tree-node-parent node)))
                       (eq node (cpl:task-tree-node (cpl:task-tree-node-path node) tree))))
                nodes)
         (= (length nodes)
            (length (remove-duplicates (mapcar #'cpl:task-tree-node-path nodes) :test #'equal))))))

(defun transport-node (index)
  "The INDEX-th (from 0) transport node of transport-all's tree."
  (nth index (cpl:task-tree-node-children (top-level-node 'transport-all))))

(defun transport-step (index step)
  "The STEP-th (from 0) perform node of the INDEX-th transport."
  (nth step (cpl:task-tree-node-children (transport-node index))))

(defun run-transport-all ()
  "Run transport-all on the cup and the milk; the actions performed."
  (with-performing ()
    (transport-all '(:cup :milk))
    (performed)))

(test an-inserted-node-runs-at-its-place-in-every-later-run
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (let ((tray (exe:insert-perform-node (action :fetching :tray) (top-level-node 'transport-all)
                                         :after (transport-node 0))))
      (is (cpl:task-tree-node-inserted-p tray))
      (is (eq :created (cpl:task-tree-node-status tray)))
      (let ((expected '((:fetching :cup) (:delivering :cup) (:fetching :tray)
                        (:fetching :milk) (:delivering :milk))))
        (is (equal expected (run-transport-all)))
        (is (equal expected (tree-actions 'transport-all)))
        (is (equal expected (run-transport-all))))
      (is (eq :succeeded (cpl:task-tree-node-status tray)))
      (is (eq tray (transport-node 1)))
      (is (equal `(,(cpl:make-path-part exe:*perform-form* 1) (cpl:top-level transport-all))
                 (cpl:task-tree-node-path tray)))
      (is (consistent-tree-p tree)))))

(test nodes-inserted-first-and-last-run-first-and-last
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (exe:insert-perform-node (action :fetching :tray) (transport-node 1) :position 0)
    (exe:insert-perform-node (action :delivering :tray) (transport-node 1))
    (let ((expected '((:fetching :cup) (:delivering :cup) (:fetching :tray)
                      (:fetching :milk) (:delivering :milk) (:delivering :tray))))
      (is (equal expected (run-transport-all)))
      (is (equal expected (tree-actions 'transport-all))))
    (is (equal '(3 1 2 4)
               (mapcar #'cpl:task-tree-node-call-number
                       (cpl:task-tree-node-children (transport-node 1)))))
    (is (consistent-tree-p tree))))

(test a-removed-node-does-not-run
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (let ((delivering (transport-step 0 1))
          (milk-paths (mapcar #'cpl:task-tree-node-path
                              (cpl:task-tree-node-children (transport-node 1)))))
      (is (eq delivering (cpl:remove-task-node delivering)))
      (is (null (cpl:task-tree-node-parent delivering)))
      (is (cpl:stale-task-tree-node-p delivering))
      (let ((expected '((:fetching :cup) (:fetching :milk) (:delivering :milk))))
        (is (equal expected (run-transport-all)))
        (is (equal expected (tree-actions 'transport-all))))
      (is (= 1 (length (cpl:task-tree-node-children (transport-node 0)))))
      (is (equal milk-paths (mapcar #'cpl:task-tree-node-path
                                    (cpl:task-tree-node-children (transport-node 1)))))
      (is (consistent-tree-p tree)))))

(test removed-and-moved-away-calls-are-readable-as-tombstones-of-their-old-parent
  (fresh-tree 'transport-all)
  (run-transport-all)
  (let ((cup (transport-node 0))
        (milk (transport-node 1)))
    (is (null (cpl:task-tree-node-tombstones cup)))
    (let ((delivering (transport-step 0 1)))
      (cpl:remove-task-node delivering)
      (is (equal (list (cons exe:*perform-form* 2)) (cpl:task-tree-node-tombstones cup))
          "the second perform of the cup's transport"))
    (let ((fetching-milk (transport-step 1 0)))
      (cpl:move-task-node fetching-milk cup)
      (is (equal (list (cons exe:*perform-form* 1)) (cpl:task-tree-node-tombstones milk)))
      (is (= 1 (length (cpl:task-tree-node-tombstones cup))) "none where the moved node went")
      (cpl:move-task-node fetching-milk milk)
      (is (= 1 (length (cpl:task-tree-node-tombstones cup)))
          "a node an edit placed leaves none when it moves on"))))

(test removing-a-whole-subtree-skips-its-call
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (cpl:remove-task-node (transport-node 0))
    (is (equal '((:fetching :milk) (:delivering :milk)) (run-transport-all)))
    (is (= 1 (length (cpl:task-tree-node-children (top-level-node 'transport-all)))))
    (is (consistent-tree-p tree))))

(test a-moved-node-runs-at-its-new-place-only
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (let ((delivering-cup (transport-step 0 1)))
      (cpl:move-task-node delivering-cup (transport-node 1) :after (transport-step 1 1))
      (is (eq (transport-node 1) (cpl:task-tree-node-parent delivering-cup)))
      (is (equal `(,(cpl:make-path-part exe:*perform-form* 3)
                   (transport :call 2) (cpl:top-level transport-all))
                 (cpl:task-tree-node-path delivering-cup)))
      (let ((expected '((:fetching :cup) (:fetching :milk) (:delivering :milk) (:delivering :cup))))
        (is (equal expected (run-transport-all)))
        (is (equal expected (tree-actions 'transport-all)))
        (is (equal expected (run-transport-all))))
      (is (eq :succeeded (cpl:task-tree-node-status delivering-cup)))
      (is (consistent-tree-p tree)))))

(test moving-a-node-within-its-parent-reorders-the-run
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (let ((milk (transport-node 1)))
      (cpl:move-task-node milk (top-level-node 'transport-all) :position 0)
      (let ((expected '((:fetching :milk) (:delivering :milk) (:fetching :cup) (:delivering :cup))))
        (is (equal expected (run-transport-all)))
        (is (equal expected (tree-actions 'transport-all))))
      (is (eq milk (transport-node 0)))
      (is (equal '((transport :call 2) (cpl:top-level transport-all)) (cpl:task-tree-node-path milk)))
      (is (consistent-tree-p tree)))))

(test a-moved-subtree-keeps-its-replacements
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (cpl:replace-task-code '(deliver-to-tray)
                           (lambda (action)
                             (exe:perform (action :delivering-on-tray (test-action-object action))))
                           (transport-step 0 1))
    (cpl:move-task-node (transport-node 0) (top-level-node 'transport-all))
    (is (equal '((:fetching :milk) (:delivering :milk)
                 (:fetching :cup) (:delivering-on-tray :cup))
               (run-transport-all)))
    (is (consistent-tree-p tree))))

(test new-calls-after-an-edit-get-paths-of-their-own
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (exe:insert-perform-node (action :fetching :tray) (top-level-node 'transport-all))
    (with-performing ()
      (transport-all '(:cup :milk :spoon :knife))
      (is (equal '((:fetching :cup) (:delivering :cup) (:fetching :milk) (:delivering :milk)
                   (:fetching :tray)
                   (:fetching :spoon) (:delivering :spoon) (:fetching :knife) (:delivering :knife))
                 (performed))))
    (is (equal '((transport) (transport :call 2) (cpl-impl::goal (exe:perform exe::?designator))
                 (transport :call 3) (transport :call 4))
               (mapcar #'cpl:task-tree-node-path-part
                       (cpl:task-tree-node-children (top-level-node 'transport-all)))))
    (is (consistent-tree-p tree))))

(test what-other-layers-derived-from-a-node-is-forgotten-when-its-place-or-parameters-change
  (fresh-tree 'transport-all)
  (run-transport-all)
  (flet ((mark-all ()
           (map nil (lambda (node) (setf (cpl:task-tree-node-derived-data node) :derived))
                (cpl:flatten-task-tree (cpl:get-top-level-task-tree 'transport-all)))))
    (mark-all)
    (let ((cup (transport-node 0))
          (milk (transport-node 1)))
      (cpl:move-task-node cup (top-level-node 'transport-all))
      (is (every #'null (mapcar #'cpl:task-tree-node-derived-data (cpl:flatten-task-tree cup)))
          "the moved subtree's paths changed")
      (is (every (lambda (node) (eq :derived (cpl:task-tree-node-derived-data node)))
                 (cpl:flatten-task-tree milk))
          "the node it was moved past kept its place")
      (mark-all)
      (let ((fetching (first (cpl:task-tree-node-children milk))))
        (setf (cpl:task-tree-node-parameters fetching) (cpl:task-tree-node-parameters fetching))
        (is (eq :derived (cpl:task-tree-node-derived-data fetching)) "the same parameters again")
        (setf (cpl:task-tree-node-parameters fetching) (list (action :fetching :tea)))
        (is (null (cpl:task-tree-node-derived-data fetching)))
        (is (eq :derived (cpl:task-tree-node-derived-data milk))))
      (cpl:remove-task-node milk)
      (is (every #'null (mapcar #'cpl:task-tree-node-derived-data (cpl:flatten-task-tree milk)))))))

(test executing-a-subtree-runs-only-that-subtree
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (exe:insert-perform-node (action :fetching :tray) (transport-node 1))
    (with-performing ()
      (is (eq :milk (cpl:execute-task-tree-node (transport-node 1))))
      (is (equal '((:fetching :milk) (:delivering :milk) (:fetching :tray)) (performed))))
    (is (= 1 (cpl:task-tree-run-count tree)))
    (is (eq :succeeded (cpl:task-tree-node-status (transport-step 1 2))))
    (is (notany #'cpl:stale-task-tree-node-p (cpl:flatten-task-tree tree)))))

(test executing-a-tree-is-its-next-run
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (cpl:move-task-node (transport-step 0 1) (transport-node 1))
    (with-performing ()
      (cpl:execute-task-tree tree)
      (is (equal '((:fetching :cup) (:fetching :milk) (:delivering :milk) (:delivering :cup))
                 (performed))))
    (is (= 2 (cpl:task-tree-run-count tree)))))

(test an-inserted-cram-function-call-runs-its-plan
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (let ((node (cpl:insert-cram-function-node (top-level-node 'transport-all) 'transport '(:tray))))
      (is (equal '((transport :call 3) (cpl:top-level transport-all)) (cpl:task-tree-node-path node)))
      (is (equal '((:fetching :cup) (:delivering :cup) (:fetching :milk) (:delivering :milk)
                   (:fetching :tray) (:delivering :tray))
                 (run-transport-all)))
      (is (= 2 (length (cpl:task-tree-node-children node))))
      (is (consistent-tree-p tree)))))

(test edits-that-would-break-the-tree-are-refused
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (signals error (cpl:move-task-node (transport-node 0) (transport-step 0 0)))
    (signals error (cpl:move-task-node (transport-node 0) (transport-node 0)))
    (signals error (exe:insert-perform-node (action :fetching :tray) tree))
    (signals error (cpl:remove-task-node tree))
    (signals error (cpl:insert-task-node (transport-node 0) '() (exe:perform-code (action :fetching :tray))))
    (signals error (exe:insert-perform-node (action :fetching :tray) (transport-node 0) :position 7))
    (let ((other (fresh-tree 'three-transports)))
      (with-performing () (three-transports))
      (signals error (cpl:move-task-node (transport-node 0) (top-level-node 'three-transports)))
      (is (cpl:task-tree-p other)))
    (let ((removed (cpl:remove-task-node (transport-step 0 0))))
      (signals error (cpl:remove-task-node removed)))
    (is (consistent-tree-p tree))))

(cpl:def-top-level-cram-function edit-yourself ()
  (exe:perform (action :fetching :cup))
  (cpl:remove-task-node (first (cpl:task-tree-node-children (cpl:current-task-tree-node)))))

(test a-tree-cannot-be-edited-by-its-own-run
  (fresh-tree 'edit-yourself)
  (with-performing ()
    (signals cpl:task-tree-busy (edit-yourself))))

(test a-node-without-code-cannot-run
  (let ((tree (fresh-tree 'transport-all)))
    (run-transport-all)
    (cpl:insert-task-node (transport-node 0) '(nothing) (cpl:make-code :sexp '(nothing)))
    (signals cpl:task-not-executable (run-transport-all))
    (is (consistent-tree-p tree))))
