#!/usr/bin/env python3
"""Writes assets/textures/ramp_256x128.png (assets/CREDITS.md: made for texmap), the known-answer
texture of tests/conventions_test.cpp: each texel holds its own coordinate,
    texel (i, j) (column i of 256, row j of 128 from the top) = (i, 2 j, 0) as 8-bit RGB,
so a frame drawn with it (nearest filtering, no mipmaps, linear colour space, unlit) decodes to
the texel that was looked up: i = round(255 r), j = round(255 g) / 2.
Standard library only (zlib and struct write the PNG)."""
import struct
import sys
import zlib

WIDTH, HEIGHT = 256, 128


def write_png(path):
    rows = bytearray()
    for j in range(HEIGHT):
        rows.append(0)  # filter type 0 (none)
        for i in range(WIDTH):
            rows.extend((i, 2 * j, 0))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    write_png(sys.argv[1] if len(sys.argv) > 1 else "assets/textures/ramp_256x128.png")
