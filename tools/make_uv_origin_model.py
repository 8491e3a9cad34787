#!/usr/bin/env python3
"""Writes assets/models/UvOrigin-glTF/UvOrigin.gltf (assets/CREDITS.md: made for texmap), the
known-answer model of tests/conventions_test.cpp (glTF's UV origin): one self-contained glTF 2.0
file (buffer and image as base64 data: URIs). And WrapRepeat.gltf, WrapMirror.gltf and
WrapClamp.gltf beside it (glTF's wrap modes): the same quad with UVs from (-1, -1) at the top-left
corner to (2, 2) at the bottom-right, and wrapS = wrapT = REPEAT (10497), MIRRORED_REPEAT (33648)
or CLAMP_TO_EDGE (33071). And TextureTransform.gltf (KHR_texture_transform): the UV-origin quad
whose base-colour texture has offset [0.5, 0] and scale [0.5, 1], and TextureTransformRotate.gltf
with rotation pi/2 and offset [0, 1].

The quad [-1, 1]^2 in the plane z = 0, facing +z, with UV (0, 0) at its top-left corner (-1, 1),
(1, 0) top-right, (0, 1) bottom-left, (1, 1) bottom-right; its material samples a 2x2 PNG,
    row 0 (the image's top):    red (255, 0, 0),  green (0, 255, 0)
    row 1:                      blue (0, 0, 255), white (255, 255, 255)
with NEAREST filters and CLAMP_TO_EDGE. glTF 2.0, "Texture coordinates": the UV (0, 0) is the
image's upper-left corner, so the quad shows red at its top-left, green top-right, blue bottom-left
and white bottom-right. Standard library only."""
import base64
import math
import json
import struct
import sys
import zlib


def png_2x2():
    rows = bytes([0, 255, 0, 0, 0, 255, 0]) + bytes([0, 0, 0, 255, 255, 255, 255])

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def model(uvs=((0, 0), (1, 0), (0, 1), (1, 1)), wrap=33071, transform=None):
    # Corners: top-left, top-right, bottom-left, bottom-right.
    positions = [(-1, 1, 0), (1, 1, 0), (-1, -1, 0), (1, -1, 0)]
    normals = [(0, 0, 1)] * 4
    indices = [2, 3, 1, 2, 1, 0]  # counter-clockwise seen from +z
    data = b"".join(struct.pack("<3f", *p) for p in positions)
    data += b"".join(struct.pack("<3f", *n) for n in normals)
    data += b"".join(struct.pack("<2f", *t) for t in uvs)
    data += b"".join(struct.pack("<H", i) for i in indices)
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    image = "data:image/png;base64," + base64.b64encode(png_2x2()).decode()
    texture_info = {"index": 0}
    if transform:
        texture_info["extensions"] = {"KHR_texture_transform": transform}
    m = {
        "asset": {"version": "2.0", "generator": "texmap tools/make_uv_origin_model.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "quad"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"name": "corners", "pbrMetallicRoughness": {
            "baseColorTexture": texture_info, "metallicFactor": 0.0}}],
        "textures": [{"sampler": 0, "source": 0}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728, "wrapS": wrap, "wrapT": wrap}],
        "images": [{"uri": image}],
        "buffers": [{"byteLength": len(data), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
            {"buffer": 0, "byteOffset": 48, "byteLength": 48, "target": 34962},
            {"buffer": 0, "byteOffset": 96, "byteLength": 32, "target": 34962},
            {"buffer": 0, "byteOffset": 128, "byteLength": 12, "target": 34963}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-1, -1, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    }
    if transform:
        m["extensionsUsed"] = ["KHR_texture_transform"]
    return m


def write(path, m):
    with open(path, "w") as f:
        json.dump(m, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else "assets/models/UvOrigin-glTF"
    write(folder + "/UvOrigin.gltf", model())
    wide = ((-1, -1), (2, -1), (-1, 2), (2, 2))
    for name, wrap in (("Repeat", 10497), ("Mirror", 33648), ("Clamp", 33071)):
        write(folder + "/Wrap" + name + ".gltf", model(wide, wrap))
    write(folder + "/TextureTransform.gltf",
          model(transform={"offset": [0.5, 0.0], "scale": [0.5, 1.0]}))
    write(folder + "/TextureTransformRotate.gltf",
          model(transform={"offset": [0.0, 1.0], "rotation": math.pi / 2}))
