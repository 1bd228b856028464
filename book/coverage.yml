# What the book covers of the notes, chapters 1-3: the one list of what is still missing.
# tests/book/test_completeness.py holds the built book to it: a section, equation or figure that
# lands must leave its pending list, so the lists shrink visibly to empty.

# Numbered headings (of the notes' table of contents) and equation tags not in the book yet.
pending:
  sections: [
    ]
  equations: [
    ]

# Every figure number of the notes and where the book shows it:
#   page: the page whose figure carries the caption "Figure N: ..." (`pending` until its chapter lands);
#   kind: `generated` (an image drawn by an executed cell) or `replacement` (what stands in, in `note`);
#   uncaptioned: the notes use the number but lost (or never had) its caption.
figures:
  # Chapter 1 of the notes numbers no heading but 1.7.1 and 1.7.2; the book numbers its sections:
  # 1.1 why vision is hard (inverse problem), 1.2 disciplines and applications (book/ch1/challenge);
  # 1.3 history, 1.3.1-1.3.6 Summer Vision Project, Hubel & Wiesel, Marr, Neocognitron, LeNet-5,
  # deep learning (book/ch1/history); 1.4 ambient light, 1.5 illusions, 1.6 tasks, 1.6.1 projection
  # (book/ch1/seeing); 1.7 with the notes' 1.7.1-1.7.2 (book/ch1/looking); 1.8.1-1.8.5 sun pictures,
  # line drawings, motion blur, raindrops, wet sand (book/ch1/everyday). See book/instructors.md.
  "1.1": {page: book/ch1/seeing, kind: generated}
  "1.2": {page: book/ch1/seeing, kind: generated}
  "1.3": {page: book/ch1/seeing, kind: generated}
  "1.4": {page: book/ch1/looking, kind: generated}
  "1.5": {page: book/ch1/looking, kind: generated}
  "1.6": {page: book/ch1/looking, kind: generated, uncaptioned: true, note: "the notes' richly detailed picture (a room of chairs); the Hubble deep field of skimage.data stands in"}
  "1.7": {page: book/ch1/looking, kind: generated, uncaptioned: true, note: "patches of Figure 1.6 shown as small images of their own"}
  "1.8": {page: book/ch1/everyday, kind: generated}
  "1.9": {page: book/ch1/everyday, kind: generated}
  "1.10": {page: book/ch1/everyday, kind: generated}
  "1.11": {page: book/ch1/everyday, kind: generated, uncaptioned: true, note: "the notes' motion-blur photograph, which review question 10 calls Figure 11; captioned here as Figure 1.11"}
  "1.12": {page: book/ch1/everyday, kind: generated}
  "1.13": {page: book/ch1/everyday, kind: generated}
  "2.1": {page: book/ch2/lighting, kind: generated}
  "2.2": {page: book/ch2/lighting, kind: generated}
  "2.3": {page: book/ch2/pinhole-camera, kind: generated}
  "2.4": {page: book/ch2/pinhole-camera, kind: generated}
  "2.5": {page: book/ch2/pinhole-camera, kind: generated}
  "2.6": {page: book/ch2/pinhole-camera, kind: generated}
  "2.7": {page: book/ch2/pinhole-camera, kind: generated}
  "2.8": {page: book/ch2/lenses, kind: generated, uncaptioned: true}
  "2.9": {page: book/ch2/lenses, kind: generated}
  "2.10": {page: book/ch2/lenses, kind: generated}
  "2.11": {page: book/ch2/lenses, kind: replacement, uncaptioned: true, note: "compound lenses and nodal points, described in words in 2.3.4; the notes number the figure but give it no caption"}
  "2.12": {page: book/ch2/lenses, kind: generated}
  "2.13": {page: book/ch2/lenses, kind: generated}
  "2.14": {page: book/ch2/acquisition, kind: generated}
  "2.15": {page: book/ch2/acquisition, kind: generated}
  "2.16": {page: book/ch2/acquisition, kind: generated}
  "2.17": {page: book/ch2/acquisition, kind: generated}
  "2.18": {page: book/ch2/digital-camera, kind: generated}
  "2.19": {page: book/ch2/digital-camera, kind: generated}
  "2.20": {page: book/ch2/sampling-aliasing, kind: generated}
  "2.21": {page: book/ch2/sampling-aliasing, kind: generated}
  "2.22": {page: book/ch2/sampling-aliasing, kind: generated}
  "2.23": {page: book/ch2/sampling-aliasing, kind: generated}
  "2.24": {page: book/ch2/colour, kind: generated}
  "2.25": {page: book/ch2/colour, kind: generated}
  "2.26": {page: book/ch2/colour, kind: generated}
  "3.1": {page: book/ch3/representing-images, kind: generated}
  "3.2": {page: book/ch3/representing-images, kind: generated}
  "3.3": {page: book/ch3/point-operations, kind: generated}
  "3.4": {page: book/ch3/histogram-shape, kind: generated}
  "3.5": {page: book/ch3/histogram-equalisation, kind: generated}
  "3.6": {page: book/ch3/local-global-operations, kind: generated, uncaptioned: true, note: "a p x p neighbourhood; the notes refer to it without a caption"}
  "3.7": {page: book/ch3/linear-filtering, kind: generated}
  "3.8": {page: book/ch3/linear-filtering, kind: generated}
  "3.9": {page: book/ch3/convolution, kind: generated}
  "3.10": {page: book/ch3/edge-detection, kind: generated, uncaptioned: true}
  "3.11": {page: book/ch3/edge-detection, kind: generated, uncaptioned: true}
  "3.12": {page: book/ch3/edge-detection, kind: generated}
  "3.13": {page: book/ch3/edge-detection, kind: generated, uncaptioned: true}
  "3.14": {page: book/ch3/edge-detection, kind: generated}
  "3.15": {page: book/ch3/edge-detection, kind: generated}
  "3.16": {page: book/ch3/second-derivatives, kind: generated}
  "3.17": {page: book/ch3/noise-and-gaussian-derivatives, kind: generated}
  "3.18": {page: book/ch3/noise-and-gaussian-derivatives, kind: generated}
  "3.19": {page: book/ch3/noise-and-gaussian-derivatives, kind: generated}
  "3.20": {page: book/ch3/noise-and-gaussian-derivatives, kind: replacement, uncaptioned: true, note: "no caption survived between 3.19 and 3.23; the unnumbered figures of the derivative-of-Gaussian kernels (3.9.1) and of the LoG kernel and its zero crossings (3.9.2) stand in, since which of them the notes numbered is not recoverable"}
  "3.21": {page: book/ch3/noise-and-gaussian-derivatives, kind: replacement, uncaptioned: true, note: "no caption survived between 3.19 and 3.23; the unnumbered figures of the derivative-of-Gaussian kernels (3.9.1) and of the LoG kernel and its zero crossings (3.9.2) stand in, since which of them the notes numbered is not recoverable"}
  "3.22": {page: book/ch3/noise-and-gaussian-derivatives, kind: replacement, uncaptioned: true, note: "no caption survived between 3.19 and 3.23; the unnumbered figures of the derivative-of-Gaussian kernels (3.9.1) and of the LoG kernel and its zero crossings (3.9.2) stand in, since which of them the notes numbered is not recoverable"}
  "3.23": {page: book/ch3/canny, kind: generated}
  "3.24": {page: book/ch3/canny, kind: generated}
  "3.25": {page: book/ch3/canny, kind: generated}
  "3.26": {page: book/ch3/corners, kind: generated}
  "3.27": {page: book/ch3/corners, kind: generated}
  "3.28": {page: book/ch3/corners, kind: generated}
  "3.29": {page: book/ch3/corners, kind: generated, uncaptioned: true}
  "3.30": {page: book/ch3/corners, kind: generated}
  "3.31": {page: book/ch3/corners, kind: generated}
  "3.32": {page: book/ch3/corners, kind: generated}
  "3.33": {page: book/ch3/corners, kind: generated}
  "3.34": {page: book/ch3/hough, kind: generated, uncaptioned: true}
  "3.35": {page: book/ch3/hough, kind: generated}
  "3.36": {page: book/ch3/hough, kind: generated}
  "3.37": {page: book/ch3/hough, kind: generated}
  "3.38": {page: book/ch3/hough, kind: generated, uncaptioned: true}
  "3.39": {page: book/ch3/hough, kind: generated, uncaptioned: true}
  "3.40": {page: book/ch3/blobs-and-scale-space, kind: generated}
  "3.41": {page: book/ch3/blobs-and-scale-space, kind: generated}
  "3.42": {page: book/ch3/sift, kind: generated}
  "3.43": {page: book/ch3/sift, kind: generated}
  "3.44": {page: book/ch3/sift, kind: generated}
  "3.45": {page: book/ch3/sift, kind: generated}
  "3.46": {page: book/ch3/sift, kind: generated}
  "3.47": {page: book/ch3/sift, kind: generated}
  "3.48": {page: book/ch3/sift-matching, kind: generated}
  "3.49": {page: book/ch3/sift-matching, kind: generated, uncaptioned: true, note: "the notes' panorama figure after 3.48: SIFT matches between two views, then the warped and blended panorama"}
