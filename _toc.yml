format: jb-book
root: book/intro
parts:
  - caption: Chapters
    chapters:
      - file: book/ch1/index
        sections:
          - file: book/ch1/challenge
          - file: book/ch1/history
          - file: book/ch1/seeing
          - file: book/ch1/looking
          - file: book/ch1/everyday
          - file: book/ch1/review
      - file: book/ch2/index
        sections:
          - file: book/ch2/lighting
          - file: book/ch2/pinhole-camera
          - file: book/ch2/lenses
          - file: book/ch2/acquisition
          - file: book/ch2/digital-camera
          - file: book/ch2/sampling-aliasing
          - file: book/ch2/colour
          - file: book/ch2/compression
          - file: book/ch2/review
      - file: book/ch3/index
        sections:
          - file: book/ch3/representing-images
          - file: book/ch3/point-operations
            sections:
              - file: book/ch3/histogram-shape
              - file: book/ch3/histogram-equalisation
              - file: book/ch3/local-global-operations
          - file: book/ch3/linear-filtering
            sections:
              - file: book/ch3/convolution
          - file: book/ch3/edge-detection
          - file: book/ch3/second-derivatives
          - file: book/ch3/noise-and-gaussian-derivatives
          - file: book/ch3/canny
          - file: book/ch3/corners
          - file: book/ch3/hough
          - file: book/ch3/blobs-and-scale-space
            sections:
              - file: book/ch3/sift
              - file: book/ch3/sift-matching
          - file: book/ch3/review
  - caption: Appendices
    chapters:
      - file: book/conventions
      - file: book/student-guide
      - file: book/instructors
      - file: book/credits
