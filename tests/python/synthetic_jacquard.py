"""A tiny synthetic dataset in Jacquard's layout (core/evaluation/jacquard_dataset.hpp), so the
distributed benchmark's tests run anywhere: per object folder, views `<i>_<object>_RGB.png`
(a dark ellipse on a noisy light floor), `_mask.png` (0/255) and `_grasps.txt` (grasps across
the ellipse's minor axis, `x;y;theta;opening;jaw`). Seeded (numpy's PCG64): the same
arguments give the same files. PNGs are written with zlib alone (no imaging library)."""
import math
import struct
import zlib
from pathlib import Path

import numpy as np


def write_png(path, image: np.ndarray) -> None:
    """8-bit gray (H, W) or RGB (H, W, 3) as a PNG file."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    h, w = image.shape[:2]
    colour = 2 if image.ndim == 3 else 0
    raw = b"".join(b"\x00" + image[y].tobytes() for y in range(h))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def make_dataset(root, objects: int = 2, views: int = 3, size_px: int = 128, seed: int = 1) -> Path:
    """`objects` folders of `views` views each under `root`; returns root."""
    rng = np.random.default_rng(seed)
    root = Path(root)
    v, u = np.mgrid[0:size_px, 0:size_px]
    for o in range(objects):
        name = f"synthetic{o:02d}"
        folder = root / name
        folder.mkdir(parents=True, exist_ok=True)
        for i in range(views):
            cu, cv = size_px / 2 + rng.uniform(-8, 8, 2)
            a, b = rng.uniform(0.26, 0.34) * size_px, rng.uniform(0.09, 0.13) * size_px
            theta = rng.uniform(0, 180)
            t = math.radians(theta)
            du, dv = u - cu, v - cv
            x, y = du * math.cos(t) + dv * math.sin(t), -du * math.sin(t) + dv * math.cos(t)
            mask = (x / a) ** 2 + (y / b) ** 2 <= 1
            floor = rng.normal(185, 6, (size_px, size_px))
            gray = np.clip(np.where(mask, 60 + rng.normal(0, 4, mask.shape), floor), 0, 255).astype(np.uint8)
            rgb = np.stack([gray, gray, (gray * 0.95).astype(np.uint8)], axis=-1)
            stem = folder / f"{i}_{name}"
            write_png(f"{stem}_RGB.png", rgb)
            write_png(f"{stem}_mask.png", mask.astype(np.uint8) * 255)
            across = (theta + 90) % 180  # the opening direction: across the minor axis
            lines = [f"{cu + s * math.cos(t):.2f};{cv + s * math.sin(t):.2f};{across + d:.2f};{2 * b + 10:.2f};"
                     f"{0.4 * b:.2f}" for s in (-0.3 * a, 0, 0.3 * a) for d in (-5, 0, 5)]
            Path(f"{stem}_grasps.txt").write_text("\n".join(lines) + "\n")
    return root
