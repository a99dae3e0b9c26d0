#!/usr/bin/env python3
"""Writes the fuzzer's seed corpus: tiny hand-made glTF files, each touching some loader features
(GLB BIN chunk, data: URIs, external files in the fuzzer's scratch folder, textures, tangents,
hierarchy and instancing, strips/fans/lines, sparse accessors, cameras, punctual lights).
Usage: fuzz/make_corpus.py [OUTPUT_DIR]   (default: fuzz/corpus next to this script)"""
import base64, json, os, struct, sys, zlib

# The files LLVMFuzzerInitialize writes into the scratch folder (keep in sync).
SCRATCH_BIN = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<4H", 0, 1, 2, 0)


def png(width, height, rgba):
    rows = b"".join(b"\x00" + bytes(rgba[y * width * 4:(y + 1) * width * 4]) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": []}], "nodes": [],
                    "meshes": [], "accessors": [], "bufferViews": [], "buffers": [{"byteLength": 0}]}

    def view(self, data):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)})
        self.bin += data
        self.doc["buffers"][0]["byteLength"] = len(self.bin)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, kind, components, component_type=5126, fmt="f", **extra):
        view = self.view(struct.pack("<%d%s" % (len(values), fmt), *values))
        self.doc["accessors"].append(dict({"bufferView": view, "componentType": component_type,
                                           "count": len(values) // components, "type": kind}, **extra))
        return len(self.doc["accessors"]) - 1

    def mesh(self, primitives):
        self.doc["meshes"].append({"primitives": primitives})
        return len(self.doc["meshes"]) - 1

    def root(self, node):
        self.doc["nodes"].append(node)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)
        return len(self.doc["nodes"]) - 1

    def triangle(self, material=None, tangents=False):
        attributes = {"POSITION": self.accessor([0, 0, 0, 1, 0, 0, 0, 1, 0], "VEC3", 3, min=[0, 0, 0], max=[1, 1, 0]),
                      "NORMAL": self.accessor([0, 0, 1] * 3, "VEC3", 3),
                      "TEXCOORD_0": self.accessor([0, 1, 1, 1, 0, 0], "VEC2", 2)}
        if tangents:
            attributes["TANGENT"] = self.accessor([1, 0, 0, 1] * 3, "VEC4", 4)
        primitive = {"attributes": attributes, "indices": self.accessor([0, 1, 2], "SCALAR", 1, 5123, "H")}
        if material is not None:
            primitive["material"] = material
        return primitive

    def gltf(self):
        doc = json.loads(json.dumps(self.doc))
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()
        return json.dumps(doc, separators=(",", ":")).encode()

    def glb(self):
        text = json.dumps(self.doc, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        data = bytes(self.bin) + b"\x00" * (-len(self.bin) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text
        if data:
            body += struct.pack("<II", len(data), 0x004E4942) + data
        return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def textured():
    b = Builder()
    image = png(2, 2, [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128])
    normal = png(2, 2, [128, 128, 255, 255] * 4)
    b.doc["images"] = [{"bufferView": b.view(image), "mimeType": "image/png"},
                       {"bufferView": b.view(normal), "mimeType": "image/png"}]
    b.doc["textures"] = [{"source": 0}, {"source": 1}]
    b.doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.5, 1], "baseColorTexture": {"index": 0}},
                           "normalTexture": {"index": 1, "scale": 0.8}}]
    b.root({"mesh": b.mesh([b.triangle(material=0, tangents=True)])})
    return b.glb()


def features():
    b = Builder()
    strip = {"attributes": {"POSITION": b.accessor([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], "VEC3", 3)}, "mode": 5}
    fan = {"attributes": {"POSITION": b.accessor([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], "VEC3", 3)}, "mode": 6}
    lines = {"attributes": {"POSITION": b.accessor([0, 0, 0, 1, 1, 1], "VEC3", 3)}, "mode": 1}
    sparse_indices = b.view(struct.pack("<I", 1))
    sparse_values = b.view(struct.pack("<3f", 2, 2, 0))
    b.doc["accessors"].append({"componentType": 5126, "count": 3, "type": "VEC3",
                               "sparse": {"count": 1, "indices": {"bufferView": sparse_indices, "componentType": 5125},
                                          "values": {"bufferView": sparse_values}}})
    sparse = {"attributes": {"POSITION": len(b.doc["accessors"]) - 1}}
    mesh = b.mesh([b.triangle(), strip, fan, lines, sparse])
    b.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.1}},
                        {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 9}}]
    b.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    b.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 0.9, 0.8], "intensity": 3, "range": 5},
        {"type": "spot", "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}},
        {"type": "directional", "intensity": 2}]}}
    b.doc["nodes"] = [
        {"children": [1, 2, 3], "translation": [1, 2, 3], "rotation": [0, 0.7071068, 0, 0.7071068]},
        {"mesh": mesh, "scale": [-1, 1, 1]},
        {"mesh": mesh, "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 5, 0, 0, 1]},
        {"children": [4, 5, 6]},
        {"camera": 1}, {"camera": 0, "translation": [0, 1, 8]},
        {"extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [0, 3, 0]}]
    b.doc["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 1}}})
    b.doc["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 2}}})
    b.doc["nodes"][3]["children"] += [7, 8]
    b.doc["scenes"][0]["nodes"] = [0]
    return b.gltf()


def external():
    doc = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
           "buffers": [{"uri": "scratch.bin", "byteLength": len(SCRATCH_BIN)}],
           "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                         {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
           "images": [{"uri": "scratch.png"}], "textures": [{"source": 0}],
           "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}]}
    return json.dumps(doc, separators=(",", ":")).encode()


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
    os.makedirs(out, exist_ok=True)
    tri = Builder()
    tri.root({"mesh": tri.mesh([tri.triangle()])})
    files = {"triangle.gltf": tri.gltf(), "triangle.glb": tri.glb(), "textured.glb": textured(),
             "features.gltf": features(), "external.gltf": external(),
             "minimal.gltf": b'{"asset":{"version":"2.0"}}'}
    for name, data in files.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
        print("%s: %d bytes" % (name, len(data)))


if __name__ == "__main__":
    main()
