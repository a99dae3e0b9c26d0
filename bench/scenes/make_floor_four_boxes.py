#!/usr/bin/env python3
"""Writes floor-four-boxes/floor-four-boxes.gltf + .bin: a 20 m floor (48 x 48 quads) and four
1.5 m boxes (8 x 8 quads a face), 7,680 triangles, one grey material, positions, normals and
texture coordinates, uint16 indices. The small-scene benchmark of issue 13 item 4 (a frame whose
cost is fixed costs, not lights). Deterministic: running it again rewrites the same bytes."""
import base64, json, os, struct

FLOOR_CELLS = 48
BOX_CELLS = 8
HALF = 10.0  # floor half extent, metres
BOXES = [(-4.0, -4.0), (4.0, -4.0), (-4.0, 4.0), (4.0, 4.0)]
BOX_HALF = 0.75


def grid(origin, du, dv, normal, cells):
    verts, idx = [], []
    for j in range(cells + 1):
        for i in range(cells + 1):
            u, v = i / cells, j / cells
            p = [origin[k] + du[k] * u + dv[k] * v for k in range(3)]
            verts.append((p, normal, (u, v)))
    for j in range(cells):
        for i in range(cells):
            a = j * (cells + 1) + i
            b, c, d = a + 1, a + cells + 1, a + cells + 2
            idx += [a, b, c, b, d, c]  # counter-clockwise seen from the normal's side: (b - a) x (c - a) = du x dv
    return verts, idx


def box_faces(cx, cz):
    h = BOX_HALF
    y0, y1 = 0.0, 2 * h
    s = 2 * h
    # (origin, du, dv, normal): du x dv points along the normal
    return [
        ((cx - h, y0, cz + h), (s, 0, 0), (0, s, 0), (0, 0, 1)),
        ((cx + h, y0, cz - h), (-s, 0, 0), (0, s, 0), (0, 0, -1)),
        ((cx + h, y0, cz + h), (0, 0, -s), (0, s, 0), (1, 0, 0)),
        ((cx - h, y0, cz - h), (0, 0, s), (0, s, 0), (-1, 0, 0)),
        ((cx - h, y1, cz + h), (s, 0, 0), (0, 0, -s), (0, 1, 0)),
        ((cx - h, y0, cz - h), (s, 0, 0), (0, 0, s), (0, -1, 0)),
    ]


def main():
    verts, idx = grid((-HALF, 0.0, HALF), (2 * HALF, 0, 0), (0, 0, -2 * HALF), (0, 1, 0), FLOOR_CELLS)
    for cx, cz in BOXES:
        for o, du, dv, n in box_faces(cx, cz):
            v, i = grid(o, du, dv, n, BOX_CELLS)
            base = len(verts)
            verts += v
            idx += [base + k for k in i]
    assert len(verts) < 65536
    pos = b"".join(struct.pack("<3f", *p) for p, _, _ in verts)
    nrm = b"".join(struct.pack("<3f", *n) for _, n, _ in verts)
    uv = b"".join(struct.pack("<2f", *t) for _, _, t in verts)
    ind = b"".join(struct.pack("<H", k) for k in idx)
    ind += b"\0" * (-len(ind) % 4)
    blob = pos + nrm + uv + ind
    lo = [min(p[k] for p, _, _ in verts) for k in range(3)]
    hi = [max(p[k] for p, _, _ in verts) for k in range(3)]
    n = len(verts)
    views = [(0, len(pos), 34962), (len(pos), len(nrm), 34962), (len(pos) + len(nrm), len(uv), 34962),
             (len(pos) + len(nrm) + len(uv), 2 * len(idx), 34963)]
    gltf = {
        "asset": {"version": "2.0", "generator": "unilight bench/scenes/make_floor_four_boxes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        # The camera 14 m back and 9 m up, looking at the floor's centre (32.7 degrees down).
        "nodes": [{"mesh": 0, "name": "floor and four boxes"},
                  {"camera": 0, "name": "camera", "translation": [0.0, 9.0, 14.0],
                   "rotation": [-0.28172, 0.0, 0.0, 0.95949]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.1, "zfar": 100.0,
                                                          "aspectRatio": 1.7778}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"name": "grey", "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.7, 0.7, 1.0],
                                                               "metallicFactor": 0.0}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": len(idx), "type": "SCALAR"},
        ],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": l, "target": t} for o, l, t in views],
        "buffers": [{"byteLength": len(blob), "uri": "floor-four-boxes.bin"}],
    }
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "floor-four-boxes")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "floor-four-boxes.bin"), "wb") as f:
        f.write(blob)
    with open(os.path.join(out, "floor-four-boxes.gltf"), "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")
    print(f"{len(idx) // 3} triangles, {n} vertices, {len(blob)} bytes")


if __name__ == "__main__":
    main()
