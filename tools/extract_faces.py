#!/usr/bin/python3
"""Writes the perception test photos from Debian's python3-skimage into a data folder.

  /usr/bin/python3 tools/extract_faces.py [OUT_DIR]      (default: data)

OUT_DIR/lfw/face_000.png .. face_099.png   LFW face crops (25 x 25 grey, upsampled 4x)
OUT_DIR/lfw/nonface_100.png .. _199.png    the subset's background patches
OUT_DIR/faces/astronaut.png                astronaut.png cropped to the face (RGB)
OUT_DIR/faces/dlib_00.png .. dlib_54.png   where libdlib19.1 is installed: its 55 colour face chips
                                           of five people (150 x 150, cheek to cheek), a second
                                           face set for the face protocol that nothing was tuned on

Only numpy and the standard library for skimage's files: PNG is read and written here (8-bit, not
interlaced); dlib's chips are JPEG, read with Pillow (python3-pil).
"""

import os
import struct
import sys
import zlib

import numpy as np

SKIMAGE_DATA = "/usr/lib/python3/dist-packages/skimage/data"
# Haar box of the face in astronaut.png is x=177 y=67 w=93 h=93; the crop runs from the
# hairline to the chin and from cheek to cheek (a face picture 0.15 m across in the twin)
ASTRONAUT_CROP = (180, 62, 90, 104)  # x, y, w, h
UPSAMPLE = 4
DLIB_JOHNS = "/usr/share/doc/libdlib19.1/examples/johns"


def write_png(path, img):
    """img: uint8, (h, w) grey or (h, w, 3) RGB."""
    img = np.ascontiguousarray(img, dtype=np.uint8)
    h, w = img.shape[:2]
    color_type = 0 if img.ndim == 2 else 2
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))  # filter 0 per row

    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data +
                struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, color_type, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def read_png(path):
    """8-bit grey/RGB/RGBA PNG without interlacing -> uint8 array."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + ": not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        length, tag = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if tag == b"IHDR":
            w, h, depth, color_type, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif tag == b"IDAT":
            idat += body
        pos += 12 + length
    if depth != 8 or interlace != 0 or color_type not in (0, 2, 6):
        raise ValueError(path + ": unsupported PNG format")
    channels = {0: 1, 2: 3, 6: 4}[color_type]
    stride = w * channels
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(h, stride + 1)
    out = np.zeros((h, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(h):
        kind, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        if kind == 0:
            cur = line
        elif kind == 1:  # sub: needs the reconstructed left pixel, one pixel at a time
            cur = line.copy()
            for x in range(channels, stride):
                cur[x] = (cur[x] + cur[x - channels]) & 0xFF
        elif kind == 2:
            cur = (line + prev) & 0xFF
        elif kind == 3:
            cur = line.copy()
            for x in range(stride):
                left = cur[x - channels] if x >= channels else 0
                cur[x] = (cur[x] + ((left + prev[x]) >> 1)) & 0xFF
        elif kind == 4:
            cur = line.copy()
            for x in range(stride):
                a = cur[x - channels] if x >= channels else 0
                b = prev[x]
                c = prev[x - channels] if x >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                cur[x] = (cur[x] + pred) & 0xFF
        else:
            raise ValueError(path + ": bad PNG filter")
        out[y] = cur
        prev = cur
    img = out.astype(np.uint8).reshape(h, w, channels)
    return img[:, :, 0] if channels == 1 else img


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "data"
    lfw_dir = os.path.join(out_dir, "lfw")
    faces_dir = os.path.join(out_dir, "faces")
    os.makedirs(lfw_dir, exist_ok=True)
    os.makedirs(faces_dir, exist_ok=True)

    crops = np.load(os.path.join(SKIMAGE_DATA, "lfw_subset.npy"))  # (200, 25, 25) in [0, 1]
    if crops.shape != (200, 25, 25):
        raise SystemExit("unexpected lfw_subset shape %s" % (crops.shape,))
    for i, crop in enumerate(crops):
        grey = np.clip(np.rint(crop * 255.0), 0, 255).astype(np.uint8)
        big = np.kron(grey, np.ones((UPSAMPLE, UPSAMPLE), dtype=np.uint8))  # nearest neighbour
        name = ("face_%03d.png" if i < 100 else "nonface_%03d.png") % i
        write_png(os.path.join(lfw_dir, name), big)

    astronaut = read_png(os.path.join(SKIMAGE_DATA, "astronaut.png"))[:, :, :3]
    x, y, w, h = ASTRONAUT_CROP
    write_png(os.path.join(faces_dir, "astronaut.png"), astronaut[y:y + h, x:x + w])
    print("wrote %d LFW crops to %s and %s" % (len(crops), lfw_dir,
                                                os.path.join(faces_dir, "astronaut.png")))
    write_dlib_chips(faces_dir)


def write_dlib_chips(faces_dir):
    """dlib's chips in the order of their sorted paths (person, then file name)."""
    if not os.path.isdir(DLIB_JOHNS):
        print("no %s (libdlib19.1): the dlib face set is left out" % DLIB_JOHNS)
        return
    from PIL import Image
    paths = sorted(os.path.join(d, f) for d, _, files in os.walk(DLIB_JOHNS) for f in files if f.endswith(".jpg"))
    for i, path in enumerate(paths):
        write_png(os.path.join(faces_dir, "dlib_%02d.png" % i), np.asarray(Image.open(path).convert("RGB")))
    print("wrote %d dlib face chips to %s" % (len(paths), faces_dir))


if __name__ == "__main__":
    main()
