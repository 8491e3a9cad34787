#!/usr/bin/env python3
"""Writes assets/textures/crate_512.png (assets/CREDITS.md: made for texmap), the 512x512 colour
texture of the frame benchmark's cube (assets/scenes/bench/cube_texture.json), a stand-in of the
same size for glmark2's own crate texture (which texmap does not copy).

The picture is a crate face: a frame 48 texels wide around four vertical planks, each plank with
a wood grain, and a diagonal brace. Per texel (x, y) at its centre (x + 0.5, y + 0.5):
    grain g = 0.5 + 0.5 sin(2 pi (x' / 23 + 0.35 sin(2 pi y' / 97))), x', y' along the plank;
    colour = mix(dark, light, 0.65 + 0.35 g), darkened by 0.55 within 2 texels of a plank seam
    or of the frame's and the brace's edges.
Fine grain and hard seams give the minified cube something to alias (nearest) and to filter.
Standard library only (zlib and struct write the PNG), as tools/make_bump_textures.py."""
import math
import struct
import sys
import zlib

SIZE = 512
FRAME = 48  # width of the frame around the planks, in texels
DARK = (0.33, 0.20, 0.09)
LIGHT = (0.80, 0.60, 0.34)


def write_png(path, width, height, pixel):
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter type 0 (none) for every row
        for x in range(width):
            rows.extend(pixel(x, y))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def to_byte(v):
    return max(0, min(255, int(round(255.0 * v))))


def grain(along, across):
    return 0.5 + 0.5 * math.sin(2 * math.pi * (across / 23.0 +
                                               0.35 * math.sin(2 * math.pi * along / 97.0)))


def seam_distance(px, py):
    """Distance in texels to the nearest seam: frame edges, plank seams, the brace's edges."""
    inner = (FRAME, SIZE - FRAME)
    d = min(abs(px - inner[0]), abs(px - inner[1]), abs(py - inner[0]), abs(py - inner[1]))
    d = min(d, px, py, SIZE - px, SIZE - py)
    inside = inner[0] < px < inner[1] and inner[0] < py < inner[1]
    if inside:
        plank = (inner[1] - inner[0]) / 4.0
        m = (px - inner[0]) % plank
        d = min(d, m, plank - m)
        # The brace: the band |x - y| < 20 from corner to corner.
        d = min(d, abs(abs(px - py) - 20.0))
    return d


def crate(x, y):
    px, py = x + 0.5, y + 0.5
    inner = (FRAME, SIZE - FRAME)
    in_frame = not (inner[0] < px < inner[1] and inner[0] < py < inner[1])
    in_brace = not in_frame and abs(px - py) < 20.0
    if in_frame:  # frame boards run along the longer side of each border strip
        horizontal = py < inner[0] or py > inner[1]
        g = grain(px, py) if horizontal else grain(py, px)
    elif in_brace:
        g = grain((px + py) / math.sqrt(2), (px - py) / math.sqrt(2))
    else:
        g = grain(py, px)
    t = 0.65 + 0.35 * g
    shade = 0.55 if seam_distance(px, py) < 2.0 else 1.0
    return [to_byte(shade * (DARK[c] + (LIGHT[c] - DARK[c]) * t)) for c in range(3)]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "assets/textures/crate_512.png"
    write_png(out, SIZE, SIZE, crate)


if __name__ == "__main__":
    main()
