;;;; The utilities layer's package: lazy lists, binding helpers and small utilities.

(defpackage #:cram-xform.utilities
  (:use #:cl)
  (:nicknames #:cut)
  (:export
   ;; lazy lists
   #:lazy-car #:lazy-cdr #:force-ll #:lazy-list #:cont #:next #:finish #:lazy-cons
   #:lazy-tail #:lazy-tail-p #:make-lazy-tail
   #:lazy-mapcar #:lazy-mapcan #:lazy-filter #:lazy-append #:lazy-take
   #:lazy-elt #:lazy-skip #:lazy-fold #:lazy-dolist
   ;; pattern variables and binding sets
   #:is-var #:is-unnamed-var #:var-value #:substitute-vars #:add-bdg #:vars-in
   #:map-pattern-spine
   #:is-bound #:is-ground #:with-vars-bound #:with-vars-strictly-bound))
