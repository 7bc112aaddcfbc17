#!/usr/bin/python3
"""Counts false percepts on every colour photograph without people that python3-skimage and
opencv-doc install, each looked at whole and scaled to 1/2 and 1/4 (smaller faces, smaller
non-faces), through `mexi perceive`: faces, and toys and Tux (LinuxLogo.jpg shows Tux: there a
Tux is no false one). The annotated set of tests/data/photos.yaml is a part of
these; this is the wider survey of docs/perception.md ("Beyond the annotated photographs").

  /usr/bin/python3 tools/photo_survey.py [--mexi build/mexi] [--config config/perception.yaml]
                                        [--detector skin_hog|skin_haar|ratio_template|blazeface]
                                        [--verify] [--scales 1 0.5 0.25]

By default `mexi perceive`'s own face detector (the config's camera_detector) finds the faces.

Needs python3-opencv (apt-get install python3-opencv) besides the two photo packages.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

try:
    import cv2
except ImportError:
    sys.stderr.write('tools/photo_survey.py: needs python3-opencv (apt-get install python3-opencv)\n')
    sys.exit(2)

FOLDERS = ['/usr/share/doc/opencv-doc/examples/data/', '/usr/lib/python3/dist-packages/skimage/data/']
# photographs (and renders) that show people or a face: not negatives
WITH_FACES = {'astronaut.png', 'messi5.jpg', 'camera.png', 'Blender_Suzanne1.jpg', 'Blender_Suzanne2.jpg'}
# photographs that show Tux
WITH_TUX = {'LinuxLogo.jpg'}
SCALES = [1.0, 0.5, 0.25]
TYPES = ['face', 'toy', 'tux']


def photos():
    for folder in FOLDERS:
        for path in sorted(glob.glob(folder + '*.jpg') + glob.glob(folder + '*.png')):
            if os.path.basename(path) in WITH_FACES:
                continue
            image = cv2.imread(path, cv2.IMREAD_COLOR)
            if image is None or min(image.shape[:2]) < 64:
                continue
            if (image[:, :, 0] == image[:, :, 1]).all() and (image[:, :, 1] == image[:, :, 2]).all():
                continue  # grey: no skin to find
            yield path, image


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--mexi', default='build/mexi')
    parser.add_argument('--config', default='config/perception.yaml')
    parser.add_argument('--detector', choices=['skin_hog', 'skin_haar', 'ratio_template', 'blazeface'],
                        help="passed to mexi perceive (default: the config's camera_detector)")
    parser.add_argument('--verify', action='store_true', help='passed to mexi perceive')
    parser.add_argument('--scales', type=float, nargs='+', default=SCALES,
                        help='the sizes each photograph is looked at, 1 its own (default 1 0.5 0.25)')
    args = parser.parse_args()
    counts = {(t, s): 0 for t in TYPES for s in args.scales}
    found = []
    looked_at = 0
    with tempfile.TemporaryDirectory() as tmp:
        for path, image in photos():
            looked_at += 1
            shows = {'tux'} if os.path.basename(path) in WITH_TUX else set()
            for scale in args.scales:
                scaled = image if scale == 1.0 else cv2.resize(
                    image, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_CUBIC)
                name = os.path.join(tmp, 'in.png')
                cv2.imwrite(name, scaled)
                extra = (['--detector', args.detector] if args.detector else []) + (['--verify'] if args.verify else [])
                subprocess.run([args.mexi, 'perceive', name, '--config', args.config, '--out', tmp] + extra,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
                with open(os.path.join(tmp, 'percepts.json')) as f:
                    false = [p for p in json.load(f)[0]['percepts'] if p['type'] not in shows]
                for p in false:
                    counts[(p['type'], scale)] += 1
                if false:
                    found.append((os.path.basename(path), scale, [(p['type'], p['box']) for p in false]))
    if looked_at == 0:
        sys.exit('no photographs: install python3-skimage and opencv-doc')
    print(f'{looked_at} colour photographs without people; false percepts at scale ' +
          ', '.join(f'{s:g}: ' + ' '.join(f'{counts[(t, s)]} {t}' for t in TYPES) for s in args.scales))
    for name, scale, percepts in found:
        print(f'  {name} at {scale:g}: ' + ', '.join(f'{t} {box}' for t, box in percepts))


if __name__ == '__main__':
    main()
