"""A PNG file from an RGBA pixel buffer (Agg's), written here with zlib instead of by PIL through savefig: every row
unfiltered (filter type 0) and compressed at LEVEL. A plot is mostly flat colour, where PIL's adaptive per-row filter
search at level 6 costs 3-6x the time of this (measured on the figures of `ehagp compare` and `ehagp plot`;
docs/benchmarks.md, round four) for files 0.8-1.3x the size of these. An image that is opaque everywhere (every figure with its white
background) is written as RGB, else as RGBA. No text chunk or timestamp: the same pixels give the same bytes.
"""
import struct
import zlib

import numpy as np

LEVEL = 1  # zlib's fastest: the paper's figures come out smaller than PIL's, a gridded `ehagp plot` 1.3x larger
SIGNATURE = b"\x89PNG\r\n\x1a\n"
METRES_PER_INCH = 0.0254


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_bytes(rgba, dpi):
    """The PNG file of an (height, width, 4) uint8 array, with its resolution (dpi) in the pHYs chunk."""
    rgba = np.asarray(rgba)
    if rgba.dtype != np.uint8 or rgba.ndim != 3 or rgba.shape[2] != 4:
        raise ValueError(f"png_bytes takes an (height, width, 4) uint8 array, not {rgba.dtype} {rgba.shape}")
    height, width = rgba.shape[:2]
    opaque = bool((rgba[..., 3] == 255).all())
    pixels = rgba[..., :3] if opaque else rgba
    rows = np.zeros((height, 1 + pixels.shape[2] * width), dtype=np.uint8)  # column 0: each row's filter type, 0
    rows[:, 1:] = pixels.reshape(height, -1)
    # IHDR: size, bit depth 8, colour type 2 (RGB) or 6 (RGBA), deflate, adaptive filtering method, no interlace.
    header = struct.pack(">IIBBBBB", width, height, 8, 2 if opaque else 6, 0, 0, 0)
    per_metre = round(dpi / METRES_PER_INCH)
    return b"".join((SIGNATURE, _chunk(b"IHDR", header), _chunk(b"pHYs", struct.pack(">IIB", per_metre, per_metre, 1)),
                     _chunk(b"IDAT", zlib.compress(rows.tobytes(), LEVEL)), _chunk(b"IEND", b"")))
