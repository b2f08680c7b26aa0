#!/usr/bin/env python3
"""Generates the project's own assets (committed; run again to regenerate them identically):

  assets/textures/tiles.png   256x256 sRGB colour texture: tiles, grout, a gradient and an
                              orientation mark (an "L" in the top-left tile) that shows any flip
  assets/models/torus.obj     a torus with positions, UVs and normals, one group, one material
  assets/models/torus.mtl     its material, using tiles.png
  tests/data/odd_size.png     a 97x61 test image

Only the Python standard library is used.
"""
import math
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")


def write_png(path, width, height, rgba_rows):
    raw = b"".join(b"\x00" + bytes(row) for row in rgba_rows)

    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def tiles():
    size, tile = 256, 32
    palette = [(200, 70, 50), (220, 170, 60), (70, 150, 90), (60, 110, 190), (150, 80, 170), (230, 230, 220)]
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            tx, ty = x // tile, y // tile
            lx, ly = x % tile, y % tile
            r, g, b = palette[(tx * 3 + ty * 5) % len(palette)]
            shade = 0.75 + 0.25 * (lx + ly) / (2 * tile)  # a gradient inside each tile
            r, g, b = int(r * shade), int(g * shade), int(b * shade)
            if lx < 2 or ly < 2:  # grout
                r, g, b = 40, 40, 45
            if tx == 0 and ty == 0 and ((6 <= lx <= 9 and 6 <= ly <= 25) or (6 <= lx <= 22 and 22 <= ly <= 25)):
                r, g, b = 250, 250, 250  # the "L": upright and unmirrored when the texture is
            row += [r, g, b, 255]
        rows.append(row)
    write_png(os.path.join(ROOT, "textures", "tiles.png"), size, size, rows)


def torus():
    R, r, nu, nv = 0.7, 0.3, 32, 16
    lines = ["# A torus made by scripts/make_assets.py: positions, UVs, normals.", "mtllib torus.mtl", "o torus", "g torus"]
    for i in range(nu + 1):
        for j in range(nv + 1):
            u, v = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            x, y, z = (R + r * math.cos(v)) * math.cos(u), r * math.sin(v), (R + r * math.cos(v)) * math.sin(u)
            lines.append(f"v {x:.6f} {y:.6f} {z:.6f}")
    for i in range(nu + 1):
        for j in range(nv + 1):
            lines.append(f"vt {4 * i / nu:.6f} {j / nv:.6f}")
    for i in range(nu + 1):
        for j in range(nv + 1):
            u, v = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            lines.append(f"vn {math.cos(v) * math.cos(u):.6f} {math.sin(v):.6f} {math.cos(v) * math.sin(u):.6f}")
    lines.append("usemtl tiles")
    idx = lambda i, j: i * (nv + 1) + j + 1
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            # counter-clockwise seen from outside
            lines.append(f"f {a}/{a}/{a} {d}/{d}/{d} {c}/{c}/{c} {b}/{b}/{b}")
    with open(os.path.join(ROOT, "models", "torus.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(ROOT, "models", "torus.mtl"), "w") as f:
        f.write("# Made by scripts/make_assets.py\nnewmtl tiles\nKd 1 1 1\nmap_Kd ../textures/tiles.png\n")


def odd_size_test_image():
    """tests/data/odd_size.png: 97x61, every pixel different, to test 1:1 drawing of the user's image."""
    w, h = 97, 61
    rows = [[v for x in range(w) for v in ((x * 255) // (w - 1), (y * 255) // (h - 1), (x * 7 + y * 13) % 256, 255)] for y in range(h)]
    write_png(os.path.join(ROOT, "..", "tests", "data", "odd_size.png"), w, h, rows)


if __name__ == "__main__":
    tiles()
    torus()
    odd_size_test_image()
