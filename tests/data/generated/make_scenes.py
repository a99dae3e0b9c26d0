#!/usr/bin/env python3
"""Writes the small generated glTF 2.0 scenes of this folder (see SOURCE.txt):

  closed-room.gltf   a 6 m x 3 m x 5 m room closed on every side (floor, four walls, roof: slabs
                     0.2 m thick), with a table and a cabinet inside; seen from outside it is a box.
  sparse-outdoor.gltf a 240 m x 240 m ground with seven small objects (0.5 to 3 m) 30 to 100 m apart.
  blend-panes.gltf   a 6 m floor and two overlapping alphaMode BLEND panes above it (thin boxes, 1 m and
                     0.5 m up), the nearer pane first in the file (tests/test_blend.cpp).

Boxes only, positions and normals, one material each (baseColorFactor, no textures), every face
wound counter-clockwise seen from outside its box. Run from anywhere: python3 make_scenes.py
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def box(lo, hi):
    """24 vertices (4 a face, outward normals) and 36 indices, counter-clockwise from outside."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    faces = [  # normal, four corners counter-clockwise seen from outside
        ((1, 0, 0), [(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)]),
        ((-1, 0, 0), [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)]),
        ((0, 1, 0), [(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)]),
        ((0, -1, 0), [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)]),
        ((0, 0, 1), [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]),
        ((0, 0, -1), [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)]),
    ]
    positions, normals, indices = [], [], []
    for n, corners in faces:
        base = len(positions)
        positions += corners
        normals += [n] * 4
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, indices


def write_gltf(path, objects):
    """objects: list of (name, [boxes], rgba) or (name, [boxes], rgba, alphaMode). One mesh and node
    per object."""
    blob = bytearray()
    accessors, views, meshes, nodes, materials = [], [], [], [], []

    def add_view(data, target):
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
        blob.extend(data)
        return len(views) - 1

    for name, boxes, rgba, *alpha_mode in objects:
        positions, normals, indices = [], [], []
        for lo, hi in boxes:
            p, n, i = box(lo, hi)
            indices += [k + len(positions) for k in i]
            positions += p
            normals += n
        pv = add_view(b"".join(struct.pack("<3f", *v) for v in positions), 34962)
        nv = add_view(b"".join(struct.pack("<3f", *v) for v in normals), 34962)
        iv = add_view(b"".join(struct.pack("<I", k) for k in indices), 34963)
        lo = [min(v[a] for v in positions) for a in range(3)]
        hi = [max(v[a] for v in positions) for a in range(3)]
        accessors.append({"bufferView": pv, "componentType": 5126, "count": len(positions), "type": "VEC3",
                          "min": lo, "max": hi})
        accessors.append({"bufferView": nv, "componentType": 5126, "count": len(normals), "type": "VEC3"})
        accessors.append({"bufferView": iv, "componentType": 5125, "count": len(indices), "type": "SCALAR"})
        materials.append({"name": name, "pbrMetallicRoughness": {"baseColorFactor": rgba, "metallicFactor": 0.0,
                                                                 "roughnessFactor": 0.8}})
        if alpha_mode:
            materials[-1]["alphaMode"] = alpha_mode[0]
        meshes.append({"name": name, "primitives": [{"attributes": {"POSITION": len(accessors) - 3,
                                                                    "NORMAL": len(accessors) - 2},
                                                     "indices": len(accessors) - 1,
                                                     "material": len(materials) - 1}]})
        nodes.append({"name": name, "mesh": len(meshes) - 1})
    gltf = {
        "asset": {"version": "2.0", "generator": "unilight tests/data/generated/make_scenes.py"},
        "scene": 0,
        "scenes": [{"nodes": list(range(len(nodes)))}],
        "nodes": nodes, "meshes": meshes, "materials": materials,
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    }
    with open(path, "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")


def closed_room():
    w, h, d, t = 6.0, 3.0, 5.0, 0.2  # interior 6 x 3 x 5 m, slabs 0.2 m thick
    shell = [
        ((-t, -t, -t), (w + t, 0, d + t)),      # floor
        ((-t, h, -t), (w + t, h + t, d + t)),   # roof
        ((-t, 0, -t), (0, h, d + t)),           # wall x = 0
        ((w, 0, -t), (w + t, h, d + t)),        # wall x = w
        ((0, 0, -t), (w, h, 0)),                # wall z = 0
        ((0, 0, d), (w, h, d + t)),             # wall z = d
    ]
    table = [((2.2, 0.7, 1.8), (3.8, 0.78, 2.8))] + [
        ((x, 0, z), (x + 0.08, 0.7, z + 0.08)) for x in (2.25, 3.67) for z in (1.85, 2.67)]
    cabinet = [((0.1, 0, 3.6), (0.7, 1.8, 4.8))]
    write_gltf(os.path.join(HERE, "closed-room.gltf"), [
        ("room shell", shell, [0.8, 0.78, 0.74, 1.0]),
        ("table", table, [0.55, 0.35, 0.2, 1.0]),
        ("cabinet", cabinet, [0.3, 0.45, 0.6, 1.0]),
    ])


def sparse_outdoor():
    ground = [((-120, -0.1, -120), (120, 0, 120))]
    props = [((-80, 0, -60), (-78, 3, -58)), ((-20, 0, -90), (-19.5, 0.5, -89.5)), ((40, 0, -40), (41, 2, -39)),
             ((90, 0, 10), (92.5, 1, 12.5)), ((-50, 0, 45), (-49, 1.5, 46)), ((10, 0, 80), (11.2, 0.6, 81.2)),
             ((60, 0, 70), (61, 2.5, 71))]
    write_gltf(os.path.join(HERE, "sparse-outdoor.gltf"), [
        ("ground", ground, [0.45, 0.5, 0.4, 1.0]),
        ("props", props, [0.7, 0.6, 0.5, 1.0]),
    ])


def blend_panes():
    # The nearer pane (seen from above) comes first in the file: a renderer that draws BLEND in file
    # order rather than back to front blends the far pane over the near one.
    write_gltf(os.path.join(HERE, "blend-panes.gltf"), [
        ("floor", [((-3, -0.1, -3), (3, 0, 3))], [0.8, 0.8, 0.8, 1.0]),
        ("near pane", [((-1.5, 0.98, -1.5), (0.5, 1.0, 0.5))], [0.9, 0.25, 0.1, 0.5], "BLEND"),
        ("far pane", [((-0.5, 0.48, -0.5), (1.5, 0.5, 1.5))], [0.1, 0.35, 0.9, 0.6], "BLEND"),
    ])


if __name__ == "__main__":
    closed_room()
    sparse_outdoor()
    blend_panes()
