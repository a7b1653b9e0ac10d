#!/usr/bin/env python3
"""Write the web app manifest's PNG icons (web/icons/icon-192.png, icon-512.png).

They are the favicon (web/favicon.svg) rasterised with the standard library only (no
ImageMagick or Pillow here): a blue rounded square with the white S-shaped load curve,
4x supersampled for smooth edges. Run once after changing the favicon:
    python3 scripts/icons.py
"""
import math
import os
import struct
import zlib

BLUE = (0x00, 0x72, 0xB2)
WHITE = (0xFF, 0xFF, 0xFF)
SS = 4  # supersampling factor per axis


def bezier(p0, p1, p2, p3, n):
    """n+1 points of a cubic Bézier curve."""
    pts = []
    for i in range(n + 1):
        t = i / n
        u = 1 - t
        pts.append(tuple(u**3 * a + 3 * u * u * t * b + 3 * u * t * t * c + t**3 * d
                         for a, b, c, d in zip(p0, p1, p2, p3)))
    return pts


def curve_points():
    """The favicon's path `M5 23 C11 23 12 9 16 9 S21 23 27 23` in its 32×32 box."""
    first = bezier((5, 23), (11, 23), (12, 9), (16, 9), 120)
    # `S`: the first control point mirrors (12, 9) about (16, 9).
    second = bezier((16, 9), (20, 9), (21, 23), (27, 23), 120)
    return first + second[1:]


def render(size):
    """RGBA rows of the icon at `size` × `size` pixels."""
    big = size * SS
    scale = big / 32.0
    radius = 6 * scale
    half_stroke = 1.5 * scale
    # Coverage grid: 0 outside, 1 blue square, 2 white stroke.
    grid = bytearray(big * big)
    for y in range(big):
        cy = y + 0.5
        for x in range(big):
            cx = x + 0.5
            dx = max(radius - cx, 0, cx - (big - radius))
            dy = max(radius - cy, 0, cy - (big - radius))
            if dx * dx + dy * dy <= radius * radius:
                grid[y * big + x] = 1
    r2 = half_stroke * half_stroke
    for (px, py) in curve_points():
        sx, sy = px * scale, py * scale
        for y in range(max(0, int(sy - half_stroke)), min(big, int(sy + half_stroke) + 2)):
            for x in range(max(0, int(sx - half_stroke)), min(big, int(sx + half_stroke) + 2)):
                if (x + 0.5 - sx) ** 2 + (y + 0.5 - sy) ** 2 <= r2:
                    grid[y * big + x] = 2
    rows = []
    n = SS * SS
    for y in range(size):
        row = bytearray([0])  # PNG filter type: none
        for x in range(size):
            counts = [0, 0, 0]
            for j in range(SS):
                base = (y * SS + j) * big + x * SS
                for i in range(SS):
                    counts[grid[base + i]] += 1
            inside = counts[1] + counts[2]
            if inside == 0:
                row += bytes(4)
                continue
            w = counts[2] / inside
            rgb = [round(b * (1 - w) + c * w) for b, c in zip(BLUE, WHITE)]
            row += bytes(rgb + [round(255 * inside / n)])
        rows.append(bytes(row))
    return rows


def png(size):
    """A PNG file (bytes) of the icon."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)
    raw = b"".join(render(size))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "web", "icons")
    os.makedirs(out, exist_ok=True)
    for size in (192, 512):
        path = os.path.join(out, f"icon-{size}.png")
        with open(path, "wb") as f:
            f.write(png(size))
        print(f"wrote {os.path.normpath(path)}")


if __name__ == "__main__":
    assert math.isclose(curve_points()[120][1], 9.0)
    main()
