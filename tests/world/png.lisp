;;;; Tests of src/world/png.lisp: PNG files with the right size and checksums.

(in-package #:cram-xform.world.tests)

(def-suite png :in world
  :description "Writing PNG files.")

(in-suite png)

(defun octets (string)
  "The bytes of the ASCII STRING."
  (map '(simple-array (unsigned-byte 8) (*)) #'char-code string))

(test checksums-are-those-of-png-and-zlib
  ;; The CRC of the IEND chunk's type, which every PNG file ends with.
  (is (= #xAE426082 (logxor #xFFFFFFFF (btr::crc-32 #xFFFFFFFF (octets "IEND")))))
  (is (= #x11E60398 (btr::adler-32 (octets "Wikipedia")))))

(test a-png-is-written-with-its-size
  (cram-xform.tests:with-temporary-directory (directory)
    (let ((file (merge-pathnames "gradient.png" directory))
          (rgb (make-array (* 3 70 30) :element-type '(unsigned-byte 8))))
      (dotimes (i (length rgb))
        (setf (aref rgb i) (mod i 256)))
      (btr:write-png file rgb 70 30)
      (is (equal '(70 30) (multiple-value-list (btr:png-size file))))
      ;; Signature, 3 chunks of 12 bytes around the header and the pixel rows
      ;; with their filter bytes, in one stored block with its 5 bytes, and
      ;; zlib's 2 header bytes and 4 checksum bytes.
      (with-open-file (stream file :element-type '(unsigned-byte 8))
        (is (= (+ 8 (* 3 12) 13 2 5 (* 30 (1+ (* 3 70))) 4) (file-length stream)))))))

(test large-images-take-several-blocks
  (let ((rows (make-array 200000 :element-type '(unsigned-byte 8) :initial-element 7)))
    (is (= (+ 2 (* 4 5) 200000 4) (length (btr::zlib-stored rows))))))

(test a-png-needs-as-many-bytes-as-pixels
  (cram-xform.tests:with-temporary-directory (directory)
    (signals btr:world-error
      (btr:write-png (merge-pathnames "short.png" directory)
                     (make-array 10 :element-type '(unsigned-byte 8)) 4 4))))
