# Real photographs that Debian 12 packages install, with every face box annotated by hand
# (x, y, width, height in image pixels: forehead/hairline to chin, cheek to cheek), looked at
# full size. `objects` lists the percept types present in the photo: any percept of another type
# is a false one. tests/perception/photo_test.cc checks perception on them (docs/perception.md,
# "Real photographs"). `missed: true` would mark a face of at least 40 px that the detector of
# real images (face.camera_detector, skin_hog as shipped) misses, `known_false` the false
# percepts it makes on a photograph: it needs neither (measured 2026-12-24). `template_missed`
# and `template_false` say the same of the paper's ratio template (face.detector, measured
# 2026-12-23). The tests fail on any other miss or false percept, and say when a marked face is
# found.
#   python3-skimage 0.19.3:        /usr/lib/python3/dist-packages/skimage/data/
#   opencv-doc 4.6.0:              /usr/share/doc/opencv-doc/examples/data/
#   libdlib19.1 19.24:             /usr/share/doc/libdlib19.1/examples/
#   python-matplotlib-data 3.6.3:  /usr/share/matplotlib/mpl-data/sample_data/
#   facedetect 0.1:                /usr/share/doc/facedetect/examples/
#   petsc3.18-doc 3.18.5:          /usr/share/doc/petsc3.18-doc/docs/_images/
photos:
  - file: /usr/lib/python3/dist-packages/skimage/data/astronaut.png
    package: python3-skimage
    objects: [face]
    faces:
      - {box: [178, 70, 90, 115], note: "Eileen Collins, frontal, smiling"}
  - file: /usr/share/doc/opencv-doc/examples/data/messi5.jpg
    package: opencv-doc
    objects: [face]
    faces:
      - {box: [224, 92, 38, 40], note: "the footballer, frontal, 38 px: under the 40 px the target counts"}
  - file: /usr/lib/python3/dist-packages/skimage/data/camera.png
    package: python3-skimage
    objects: [face]
    faces:
      - {box: [175, 95, 80, 100], grey: true, note: "the cameraman, three-quarter profile, a grey photograph"}
  # photographs without people (or toys, or Tux): every percept on them is false
  - {file: /usr/lib/python3/dist-packages/skimage/data/coffee.png, package: python3-skimage, objects: []}
  - {file: /usr/lib/python3/dist-packages/skimage/data/chelsea.png, package: python3-skimage, objects: []}
  - {file: /usr/lib/python3/dist-packages/skimage/data/rocket.jpg, package: python3-skimage, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/baboon.jpg, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/smarties.png, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/fruits.jpg, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/home.jpg, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/HappyFish.jpg, package: opencv-doc, objects: [], template_false: 1}  # false: face 9x10 at 13,23
  - {file: /usr/share/doc/opencv-doc/examples/data/squirrel_cls.jpg, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/stuff.jpg, package: opencv-doc, objects: []}
  # dlib's example photographs (libdlib19.1): nine from PASCAL VOC 2011 with every face boxed in
  # dlib's training.xml / testing.xml (square boxes, mid-forehead to chin); here each box is
  # grown upwards by 0.2 and downwards by 0.1 of its width to this file's forehead-to-chin
  # convention (checked by eye on 2008_001322.jpg). Faces of 37 px are under the 40 px counted.
  - file: /usr/share/doc/libdlib19.1/examples/faces/2007_007763.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [194, 83, 37, 48], note: "dlib training.xml"}
      - {box: [158, 107, 37, 48], note: "dlib training.xml"}
      - {box: [381, 80, 45, 58], note: "dlib training.xml"}
      - {box: [94, 191, 37, 48], note: "dlib training.xml"}
      - {box: [178, 207, 37, 48], note: "dlib training.xml"}
      - {box: [294, 79, 37, 48], note: "dlib training.xml"}
      - {box: [309, 224, 45, 58], note: "dlib training.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_002079.jpg
    package: libdlib19.1
    template_false: 1  # face 24x27 at 335,168
    objects: [face]
    faces:
      - {box: [407, 159, 37, 48], note: "dlib training.xml"}
      - {box: [122, 127, 37, 48], note: "dlib training.xml"}
      - {box: [346, 131, 37, 48], note: "dlib training.xml"}
      - {box: [433, 160, 53, 68], template_missed: true, note: "dlib training.xml"}
      - {box: [62, 127, 37, 48], note: "dlib training.xml"}
      - {box: [41, 185, 44, 57], template_missed: true, note: "dlib training.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_001009.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [145, 64, 76, 99], template_missed: true, note: "dlib training.xml"}
      - {box: [125, 196, 90, 118], template_missed: true, note: "dlib training.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_001322.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [104, 147, 76, 99], note: "dlib training.xml"}
      - {box: [232, 205, 63, 82], note: "dlib training.xml"}
      - {box: [344, 137, 90, 117], template_missed: true, note: "dlib training.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_002470.jpg
    package: libdlib19.1
    template_false: 3  # face 40x46 at 289,81; face 13x15 at 408,294; face 9x11 at 228,260
    objects: [face]
    faces:
      - {box: [274, 171, 52, 69], note: "dlib testing.xml"}
      - {box: [55, 147, 44, 57], template_missed: true, note: "dlib testing.xml"}
      - {box: [146, 159, 37, 48], note: "dlib testing.xml"}
      - {box: [329, 46, 44, 57], template_missed: true, note: "dlib testing.xml"}
      - {box: [233, 65, 44, 57], note: "dlib testing.xml"}
      - {box: [178, 79, 37, 48], note: "dlib testing.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_002506.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [329, 56, 109, 142], note: "dlib testing.xml"}
      - {box: [224, 77, 91, 118], template_missed: true, note: "dlib testing.xml"}
      - {box: [125, 47, 90, 118], template_missed: true, note: "dlib testing.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_004176.jpg
    package: libdlib19.1
    template_false: 1  # face 15x17 at 324,321
    objects: [face]
    faces:
      - {box: [206, 223, 37, 48], note: "dlib testing.xml"}
      - {box: [162, 111, 37, 48], note: "dlib testing.xml"}
      - {box: [190, 75, 37, 48], note: "dlib testing.xml"}
      - {box: [326, 71, 37, 48], note: "dlib testing.xml"}
      - {box: [222, 91, 37, 48], note: "dlib testing.xml"}
      - {box: [110, 79, 37, 48], note: "dlib testing.xml"}
      - {box: [282, 95, 37, 48], note: "dlib testing.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2008_007676.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [226, 55, 37, 48], note: "dlib testing.xml"}
      - {box: [194, 104, 44, 57], template_missed: true, note: "dlib testing.xml"}
      - {box: [262, 123, 37, 48], note: "dlib testing.xml"}
      - {box: [366, 127, 37, 48], note: "dlib testing.xml"}
      - {box: [314, 115, 37, 48], note: "dlib testing.xml"}
      - {box: [107, 131, 52, 69], template_missed: true, note: "dlib testing.xml"}
      - {box: [137, 75, 44, 57], template_missed: true, note: "dlib testing.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/2009_004587.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [154, 31, 75, 98], note: "dlib testing.xml"}
      - {box: [266, 267, 63, 82], template_missed: true, note: "dlib testing.xml"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/Tom_Cruise_avp_2014_4.jpg
    package: libdlib19.1
    objects: [face]
    faces:
      - {box: [95, 170, 410, 530], note: "the actor, frontal, smiling, the face fills the photograph"}
  - file: /usr/share/doc/libdlib19.1/examples/faces/bald_guys.jpg
    package: libdlib19.1
    template_false: 1  # face 64x73 at 595,1455: the hand holding a telephone
    objects: [face]
    faces:  # a collage of 24 portraits of four actors, frontal to three-quarter
      - {box: [60, 55, 167, 225], template_missed: true}
      - {box: [338, 30, 100, 135], template_missed: true}
      - {box: [560, 65, 175, 222]}
      - {box: [873, 78, 155, 205]}
      - {box: [327, 230, 120, 137]}
      - {box: [55, 350, 185, 225]}
      - {box: [307, 420, 180, 200]}
      - {box: [547, 395, 206, 220]}
      - {box: [873, 390, 174, 197]}
      - {box: [60, 690, 167, 187], template_missed: true}
      - {box: [387, 770, 240, 307]}
      - {box: [760, 783, 193, 247]}
      - {box: [47, 950, 166, 200], template_missed: true}
      - {box: [60, 1263, 193, 240]}
      - {box: [347, 1223, 240, 294]}
      - {box: [753, 1210, 200, 253]}
      - {box: [1463, 125, 287, 310], template_missed: true}
      - {box: [1814, 400, 112, 153]}
      - {box: [1641, 703, 98, 114], template_missed: true}
      - {box: [1063, 703, 194, 234]}
      - {box: [1127, 1037, 127, 166]}
      - {box: [1077, 1290, 186, 207]}
      - {box: [1447, 1310, 127, 147]}
      - {box: [1777, 1303, 166, 187]}
  - {file: /usr/share/doc/libdlib19.1/examples/faces/dogs.jpg, package: libdlib19.1, objects: [], template_false: 1}  # dogs, no person; the template's false face: 28x31 at 185,448
  - {file: /usr/share/doc/libdlib19.1/examples/mmod_cars_test_image.jpg, package: libdlib19.1, objects: [], template_false: 1}  # false: face 21x23 at 744,97
  - {file: /usr/share/doc/libdlib19.1/examples/mmod_cars_test_image2.jpg, package: libdlib19.1, objects: []}  # a pedestrian far off, face ~2 px
  # the same portrait of Grace Hopper in two crops, from two packages
  - file: /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
    package: python-matplotlib-data
    objects: [face]
    faces:
      - {box: [172, 140, 180, 188], template_missed: true, note: "frontal, glasses, a dark cap over the forehead"}
  - file: /usr/share/doc/facedetect/examples/grace_hopper_512x512.jpg
    package: facedetect
    template_false: 1  # face 16x18 at 95,173
    objects: [face]
    faces:
      - {box: [172, 122, 180, 185], template_missed: true, note: "the same portrait cropped square"}
  - {file: /usr/share/doc/facedetect/examples/640px-IceBlockNearJoekullsarlon.jpg, package: facedetect, objects: []}
  # petsc3.18-doc's portraits of PETSc's developers (docs/_images/), boxed by hand on
  # 2026-12-24 after the detectors' settings were chosen: held out, nothing was tuned on them
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/buschelman.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [444, 121, 238, 282], template_missed: true, note: "frontal, smiling, a poster of letters behind"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/dave.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [137, 160, 415, 656], template_missed: true, note: "frontal, beard, a passport photograph"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/dinesh.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [183, 118, 205, 229], template_missed: true, note: "frontal, darker skin, moustache"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/dmitry.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [113, 149, 244, 253], note: "frontal, glasses"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/peter.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [17, 14, 39, 48], note: "75 px thumbnail, turned a little"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/sarich.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [26, 19, 31, 36], note: "89 px thumbnail, glasses, leaves behind"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/sean.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [32, 21, 125, 165], grey: true, note: "a grey photograph, tilted, glasses"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/todd.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [56, 24, 66, 90], note: "frontal, glasses, suit"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/victor.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [59, 53, 63, 74], note: "glasses, curly hair, a monitor beside"}
  - file: /usr/share/doc/petsc3.18-doc/docs/_images/victorminden.jpg
    package: petsc3.18-doc
    objects: [face]
    faces:
      - {box: [15, 20, 38, 42], note: "75 px thumbnail, blurred, glasses"}
