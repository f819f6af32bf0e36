;;;; PNG files of RGB images, written without a library: stored deflate blocks with CRC-32 and Adler-32.

(in-package #:cram-xform.world)

(deftype octets ()
  "A simple vector of bytes."
  '(simple-array (unsigned-byte 8) (*)))

(defparameter *png-signature*
  (coerce #(137 80 78 71 13 10 26 10) 'octets)
  "The eight bytes every PNG file starts with.")

(defvar *crc-table*
  (let ((table (make-array 256 :element-type '(unsigned-byte 32))))
    (dotimes (n 256 table)
      (let ((c n))
        (dotimes (k 8)
          (setf c (if (logbitp 0 c)
                      (logxor #xEDB88320 (ash c -1))
                      (ash c -1))))
        (setf (aref table n) c))))
  "The CRC-32 of each byte value, for PNG's chunk checksums.")

(defun crc-32 (crc bytes &key (start 0) (end (length bytes)))
  "CRC continued over BYTES from START to END (CRC starts as #xFFFFFFFF and is
finished by a logxor with it)."
  (declare (type (unsigned-byte 32) crc) (type octets bytes) (type fixnum start end)
           (optimize (speed 3) (safety 0)))
  (let ((table *crc-table*))
    (declare (type (simple-array (unsigned-byte 32) (256)) table))
    (loop for i of-type fixnum from start below end
          do (setf crc (logxor (aref table (logand (logxor crc (aref bytes i)) #xFF))
                               (ash crc -8))))
    crc))

(defun adler-32 (bytes)
  "The Adler-32 checksum of BYTES, as zlib streams end with."
  (declare (type octets bytes) (optimize (speed 3) (safety 0)))
  (let ((a 1) (b 0))
    (declare (type (unsigned-byte 32) a b))
    ;; 5552 bytes is zlib's bound before the sums must be reduced.
    (loop for start of-type fixnum from 0 below (length bytes) by 5552
          do (loop for i of-type fixnum from start below (min (length bytes) (+ start 5552))
                   do (incf a (aref bytes i))
                      (incf b a))
             (setf a (mod a 65521)
                   b (mod b 65521)))
    (logior (ash b 16) a)))

(defun write-u32 (value stream)
  "Write VALUE to STREAM as 4 bytes, most significant first."
  (loop for shift from 24 downto 0 by 8
        do (write-byte (ldb (byte 8 shift) value) stream)))

(defun write-chunk (type data stream)
  "Write the PNG chunk of TYPE (four letters) holding the bytes DATA to STREAM."
  (let ((type-bytes (map 'octets #'char-code type)))
    (write-u32 (length data) stream)
    (write-sequence type-bytes stream)
    (write-sequence data stream)
    (write-u32 (logxor #xFFFFFFFF
                       (crc-32 (crc-32 #xFFFFFFFF type-bytes) data))
               stream)))

(defun zlib-stored (bytes)
  "BYTES as a zlib stream of uncompressed deflate blocks."
  (let* ((block-size 65535)
         (blocks (max 1 (ceiling (length bytes) block-size)))
         (out (make-array (+ 2 (* 5 blocks) (length bytes) 4) :element-type '(unsigned-byte 8)))
         (position 2))
    (setf (aref out 0) #x78 (aref out 1) #x01)
    (dotimes (index blocks)
      (let* ((start (* index block-size))
             (end (min (length bytes) (+ start block-size)))
             (size (- end start)))
        (setf (aref out position) (if (= index (1- blocks)) 1 0)
              (aref out (+ position 1)) (ldb (byte 8 0) size)
              (aref out (+ position 2)) (ldb (byte 8 8) size)
              (aref out (+ position 3)) (ldb (byte 8 0) (logxor size #xFFFF))
              (aref out (+ position 4)) (ldb (byte 8 8) (logxor size #xFFFF)))
        (replace out bytes :start1 (+ position 5) :start2 start :end2 end)
        (incf position (+ 5 size))))
    (let ((checksum (adler-32 bytes)))
      (loop for shift from 24 downto 0 by 8
            do (setf (aref out position) (ldb (byte 8 shift) checksum))
               (incf position)))
    out))

(defun write-png (pathname rgb width height)
  "Write the RGB image RGB (3 bytes per pixel, rows from the top) of WIDTH x
HEIGHT pixels to the PNG file PATHNAME; returns PATHNAME."
  (unless (= (length rgb) (* 3 width height))
    (world-error "An RGB image of ~dx~d pixels needs ~d bytes, not ~d."
                 width height (* 3 width height) (length rgb)))
  (let ((rows (make-array (* height (1+ (* 3 width))) :element-type '(unsigned-byte 8)))
        (header (make-array 13 :element-type '(unsigned-byte 8) :initial-element 0)))
    (dotimes (row height)
      ;; Each row starts with its filter type, 0: none.
      (replace rows rgb :start1 (1+ (* row (1+ (* 3 width))))
                        :start2 (* row 3 width) :end2 (* (1+ row) 3 width)))
    (loop for value in (list width height)
          for offset in '(0 4)
          do (loop for shift from 24 downto 0 by 8
                   for i from offset
                   do (setf (aref header i) (ldb (byte 8 shift) value))))
    ;; 8 bits per sample, colour type 2 (RGB), deflate, no filter choice, no interlace.
    (setf (aref header 8) 8 (aref header 9) 2)
    (with-open-file (stream pathname :direction :output :element-type '(unsigned-byte 8)
                                     :if-exists :supersede)
      (write-sequence *png-signature* stream)
      (write-chunk "IHDR" header stream)
      (write-chunk "IDAT" (zlib-stored rows) stream)
      (write-chunk "IEND" (make-array 0 :element-type '(unsigned-byte 8)) stream))
    pathname))

(defun png-size (pathname)
  "The width and height of the PNG file PATHNAME, as two values, from its header."
  (with-open-file (stream pathname :element-type '(unsigned-byte 8))
    (let ((start (make-array 24 :element-type '(unsigned-byte 8))))
      (unless (and (= 24 (read-sequence start stream))
                   (equalp *png-signature* (subseq start 0 8))
                   (equalp (map 'octets #'char-code "IHDR") (subseq start 12 16)))
        (world-error "~a is not a PNG file." pathname))
      (flet ((u32 (offset)
               (loop for i from offset below (+ offset 4)
                     for value = (aref start i) then (+ (* value 256) (aref start i))
                     finally (return value))))
        (values (u32 16) (u32 20))))))
