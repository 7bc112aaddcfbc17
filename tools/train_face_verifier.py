#!/usr/bin/python3
"""Trains the face verifier (src/perception/faces/face_verifier.h): a linear SVM over the HOG of the
face around each ratio-template window, and writes config/face_verifier.yaml. It trains on the
tuned part of every face set only and then reports the held-out part (docs/perception.md,
section 2.6):

  tuned (trained on): LFW faces 0-49 and non-faces 100-149, dlib's chips 0-21, the tuned
      photographs of tests/data/photos.yaml, the photo survey's photographs without people;
  held out (reported): LFW faces 50-99 and non-faces 150-199, dlib's chips 22-54, the other
      photographs of tests/data/photos.yaml.

  /usr/bin/python3 tools/train_face_verifier.py [--mexi build/mexi] [--out config/face_verifier.yaml]

The windows are the template's own: `mexi perceive --debug --detector ratio_template` on each
picture with the verifier off. Needs python3-opencv and python3-yaml (apt-get install python3-opencv python3-yaml) besides
the photo packages that tools/setup.sh test installs.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

try:
    import cv2
    import numpy as np
    import yaml
except ImportError:
    sys.stderr.write('tools/train_face_verifier.py: needs python3-opencv and python3-yaml\n')
    sys.exit(2)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'tools'))
import photo_survey  # noqa: E402  (the survey's photographs without people)

# the crop and HOG geometry (FaceVerifierModel's fields)
MODEL = {'side_fraction': 1.2, 'centre_y': 0.55, 'size_px': 32, 'block_px': 16, 'stride_px': 8, 'cell_px': 8,
         'bins': 9}
SVM_C = 0.1
SEED = 1
POSITIVE_COPIES = 20   # each tuned face window, shifted, scaled and mirrored
NEGATIVE_COPIES = 3    # each tuned non-face window
RANDOM_WINDOWS = 30    # random windows a survey photograph adds
TUNED_PHOTOS = ['skimage', 'opencv-doc', '2007_007763', '2008_002079', '2008_001009', '2008_001322', 'matplotlib']
DLIB_TUNED = 22        # chips 0..21
LFW_TUNED = 50         # faces 0..49, non-faces 100..149


def tint(grey):
    """The skin tone the scene builder prints a grey LFW face in (src/sim/scene_builder.cc)."""
    g = grey.astype(np.float32) / 255.0
    return np.clip(np.dstack([g * 140 * 1.2, g * 172 * 1.2, g * 224 * 1.2]), 0, 255).astype(np.uint8)


def crop_rect(window, m=MODEL):
    x, y, w, h = window
    side = m['side_fraction'] * w
    cx, cy = x + 0.5 * w, y + m['centre_y'] * h
    s = max(1, math.floor(side + 0.5))
    return math.floor(cx - 0.5 * side + 0.5), math.floor(cy - 0.5 * side + 0.5), s


def crop(bgr, window, m=MODEL):
    """As FaceVerifier::Score cuts it: the square, its part beyond the image the edge repeated,
    grey, scaled to size_px."""
    x0, y0, s = crop_rect(window, m)
    H, W = bgr.shape[:2]
    ix0, iy0, ix1, iy1 = max(x0, 0), max(y0, 0), min(x0 + s, W), min(y0 + s, H)
    if ix1 <= ix0 or iy1 <= iy0:
        return None
    patch = cv2.copyMakeBorder(bgr[iy0:iy1, ix0:ix1], iy0 - y0, y0 + s - iy1, ix0 - x0, x0 + s - ix1,
                               cv2.BORDER_REPLICATE)
    grey = cv2.cvtColor(patch, cv2.COLOR_BGR2GRAY)
    n = m['size_px']
    return cv2.resize(grey, (n, n), interpolation=cv2.INTER_AREA if s > n else cv2.INTER_LINEAR)


def hog(m=MODEL):
    n, b, st, c = m['size_px'], m['block_px'], m['stride_px'], m['cell_px']
    return cv2.HOGDescriptor((n, n), (b, b), (st, st), (c, c), m['bins'])


def pictures():
    """(key, image, part, kind): kind 'face' (its accepted windows are faces), 'none' (every
    window is none) or 'photo' (windows on an annotated face are faces, the others none)."""
    for i in range(100):
        grey = cv2.imread(os.path.join(ROOT, f'data/lfw/face_{i:03d}.png'), cv2.IMREAD_GRAYSCALE)
        yield f'lfw{i:03d}', cv2.resize(tint(grey), (200, 200), interpolation=cv2.INTER_CUBIC), \
            'tuned' if i < LFW_TUNED else 'held', 'face'
    for i in range(100, 200):
        grey = cv2.imread(os.path.join(ROOT, f'data/lfw/nonface_{i:03d}.png'), cv2.IMREAD_GRAYSCALE)
        yield f'nonface{i:03d}', cv2.resize(tint(grey), (200, 200), interpolation=cv2.INTER_CUBIC), \
            'tuned' if i < 100 + LFW_TUNED else 'held', 'none'
    i = 0
    while os.path.exists(os.path.join(ROOT, f'data/faces/dlib_{i:02d}.png')):
        yield f'dlib{i:02d}', cv2.imread(os.path.join(ROOT, f'data/faces/dlib_{i:02d}.png')), \
            'tuned' if i < DLIB_TUNED else 'held', 'face'
        i += 1
    for path, image in photo_survey.photos():
        for scale in photo_survey.SCALES:
            scaled = image if scale == 1.0 else cv2.resize(image, None, fx=scale, fy=scale,
                                                            interpolation=cv2.INTER_AREA)
            yield f'survey_{os.path.basename(path)}_{scale:g}', scaled, 'tuned', 'none'
    with open(os.path.join(ROOT, 'tests/data/photos.yaml')) as f:
        photos = yaml.safe_load(f)['photos']
    for p in photos:
        tuned = any(t in p['file'] for t in TUNED_PHOTOS)
        if os.path.exists(p['file']) and (p.get('faces') or not tuned):
            boxes = [face['box'] for face in p.get('faces', []) if not face.get('grey')]
            yield ('photo_' + os.path.basename(p['file']), cv2.imread(p['file']), 'tuned' if tuned else 'held',
                   ('photo', boxes))


def windows(mexi, config, tmp, key, image):
    """The template's windows on the picture: (window, score, verdict)."""
    path = os.path.join(tmp, key + '.png')
    cv2.imwrite(path, image)
    out = os.path.join(tmp, key)
    subprocess.run([mexi, 'perceive', path, '--out', out, '--config', config, '--debug', '--detector', 'ratio_template'],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, 'percepts.json')) as f:
        frame = json.load(f)[0]
    return [(c['window'], c['score'], c['verdict']) for c in frame['face_candidates'] if 'window' in c]


def on_face(window, boxes):
    cx, cy = window[0] + window[2] / 2, window[1] + window[3] / 2
    return any(b[0] <= cx <= b[0] + b[2] and b[1] <= cy <= b[1] + b[3] for b in boxes)


def labelled(mexi, config):
    """(part, label, image, window, key): label 1 for a face's window, -1 for any other."""
    samples = []
    with tempfile.TemporaryDirectory() as tmp:
        items = list(pictures())
        with ThreadPoolExecutor(max(1, os.cpu_count() or 1)) as pool:
            found = list(pool.map(lambda it: windows(mexi, config, tmp, it[0], it[1]), items))
    for (key, image, part, kind), ws in zip(items, found):
        for window, score, verdict in ws:
            if kind == 'face':
                if verdict == 'face':
                    samples.append((part, 1, image, window, key))
            elif kind == 'none':
                samples.append((part, -1, image, window, key))
            elif on_face(window, kind[1]):
                if verdict == 'face':
                    samples.append((part, 1, image, window, key))
            else:
                samples.append((part, -1, image, window, key))
        if kind == 'none' and key.startswith('survey_'):
            samples.append((part, 0, image, None, key))  # random windows, drawn when training
    return samples


def training_set(samples, describe):
    rng = np.random.default_rng(SEED)
    features, labels = [], []

    def add(image, window, label, copies):
        for j in range(copies):
            if copies > 1:
                dx, dy = rng.uniform(-0.08, 0.08, 2) * window[2]
                k = rng.uniform(0.88, 1.12)
                w, h = window[2] * k, window[3] * k
                moved = (window[0] + dx + (window[2] - w) / 2, window[1] + dy + (window[3] - h) / 2, w, h)
            else:
                moved = window
            c = crop(image, moved)
            if c is None:
                continue
            features.append(describe.compute(cv2.flip(c, 1) if j % 2 else c).ravel())
            labels.append(label)

    for part, label, image, window, key in samples:
        if part != 'tuned':
            continue
        if label == 1:
            add(image, window, 1, POSITIVE_COPIES)
        elif label == -1:
            add(image, window, -1, NEGATIVE_COPIES)
        else:
            H, W = image.shape[:2]
            for _ in range(RANDOM_WINDOWS):
                w = rng.uniform(12, max(13, min(W, H) / 2))
                x, y = rng.uniform(0, max(1, W - w)), rng.uniform(0, max(1, H - w * 16 / 14))
                add(image, (x, y, w, w * 16 / 14), -1, 1)
    return np.array(features, np.float32), np.array(labels, np.int32)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--mexi', default=os.path.join(ROOT, 'build/mexi'))
    parser.add_argument('--config', default=os.path.join(ROOT, 'config/perception.yaml'))
    parser.add_argument('--out', default=os.path.join(ROOT, 'config/face_verifier.yaml'))
    args = parser.parse_args()
    with open(args.config) as f:
        config = yaml.safe_load(f)
    config['face'].pop('verifier', None)  # the template's windows, as they are without it
    with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
        yaml.safe_dump(config, f)
        plain_config = f.name
    try:
        samples = labelled(args.mexi, plain_config)
    finally:
        os.unlink(plain_config)
    describe = hog()
    x, y = training_set(samples, describe)
    svm = cv2.ml.SVM_create()
    svm.setType(cv2.ml.SVM_C_SVC)
    svm.setKernel(cv2.ml.SVM_LINEAR)
    svm.setC(SVM_C)
    svm.train(x, cv2.ml.ROW_SAMPLE, y)
    weights = svm.getSupportVectors()[0].astype(np.float64)  # a linear SVM keeps one: the normal
    rho = svm.getDecisionFunction(0)[0]
    margin = x.astype(np.float64) @ weights - rho
    sign = 1.0 if margin[y == 1].mean() > margin[y == -1].mean() else -1.0  # faces > 0
    # as the file holds them (6 significant digits), so the figures below are the file's
    weights = np.array([float(f'{v:g}') for v in sign * weights])
    bias = float(f'{-sign * rho:g}')

    def score(image, window):
        return float(describe.compute(crop(image, window)).ravel().astype(np.float64) @ weights + bias)

    print(f'trained on {len(y)} crops ({int((y == 1).sum())} of faces)')
    for part in ['tuned', 'held']:
        for label, name in [(1, 'faces'), (-1, 'non-faces')]:
            s = np.array([score(img, w) for p, l, img, w, _ in samples if p == part and l == label])
            kept = ', '.join(f'> {t:g}: {np.mean(s > t):.3f}' for t in [-1.0, -0.5, 0.0])
            print(f'  {part:5} {name:9} {len(s):4} windows, share scored {kept}')
    with open(args.out, 'w') as f:
        f.write('# The face verifier (src/perception/faces/face_verifier.h), written by\n'
                '# tools/train_face_verifier.py: do not edit by hand, run the tool again.\n')
        f.write(f'trained_on: "tuned parts only: LFW faces 0-{LFW_TUNED - 1} and non-faces 100-{99 + LFW_TUNED}, '
                f'dlib chips 0-{DLIB_TUNED - 1}, the tuned photographs, the photo survey; '
                f'{len(y)} crops, {int((y == 1).sum())} of faces"\n')
        for k in MODEL:
            f.write(f'{k}: {MODEL[k]}\n')
        f.write(f'bias: {bias:g}\n')
        f.write('weights: [' + ', '.join(f'{v:g}' for v in weights) + ']\n')
    print('wrote', os.path.relpath(args.out, ROOT))


if __name__ == '__main__':
    main()
