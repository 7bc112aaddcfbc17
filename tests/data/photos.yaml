# Real photographs that Debian 12 packages install, with every face box annotated by hand
# (x, y, width, height in image pixels: forehead/hairline to chin, cheek to cheek), looked at
# full size. `objects` lists the percept types present in the photo: any percept of another type
# is a false one. tests/perception/photo_test.cc checks perception on them (docs/perception.md,
# "Real photographs").
#   python3-skimage 0.19.3: /usr/lib/python3/dist-packages/skimage/data/
#   opencv-doc 4.6.0:       /usr/share/doc/opencv-doc/examples/data/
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
  - {file: /usr/share/doc/opencv-doc/examples/data/HappyFish.jpg, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/squirrel_cls.jpg, package: opencv-doc, objects: []}
  - {file: /usr/share/doc/opencv-doc/examples/data/stuff.jpg, package: opencv-doc, objects: []}
