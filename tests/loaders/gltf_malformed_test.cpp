// Malformed and unsafe glTF files, each made here by breaking a valid one in one way: every case
// must be an Error of the right kind whose message names the file and the problem — no crash, no
// hang, no read outside the scene's folder.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "expect_error.h"
#include "test_files.h"
#include "unilight/loaders.h"

namespace unilight {
namespace {

using testing::GltfBuilder;
using testing::TempDir;
using Json = nlohmann::json;
constexpr ErrorKind kInvalid = ErrorKind::InvalidFile;

void put32(std::vector<uint8_t>& bytes, size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + size_t(i)] = uint8_t(value >> (8 * i));
}

// ---- the GLB container ---------------------------------------------------------------------------

TEST(GltfMalformed, TruncatedGlb) {
  TempDir dir;
  std::vector<uint8_t> glb = GltfBuilder::triangle().glbBytes();
  glb.resize(glb.size() / 2);
  std::string path = dir.write("cut.glb", glb);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "truncated", "header says"});
}

TEST(GltfMalformed, GlbShorterThanItsHeader) {
  TempDir dir;
  std::string path = dir.write("tiny.glb", std::string("glTF\x02\0", 6));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "truncated", "6 bytes"});
}

TEST(GltfMalformed, GlbWrongMagic) {
  TempDir dir;
  std::vector<uint8_t> glb = GltfBuilder::triangle().glbBytes();
  glb[0] = 'X';
  std::string path = dir.write("magic.glb", glb);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "wrong magic"});
}

TEST(GltfMalformed, GlbWrongVersion) {
  TempDir dir;
  std::vector<uint8_t> glb = GltfBuilder::triangle().glbBytes();
  put32(glb, 4, 1);
  std::string path = dir.write("v1.glb", glb);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "GLB version 1"});
}

TEST(GltfMalformed, GlbChunkPastTheEnd) {
  TempDir dir;
  std::vector<uint8_t> glb = GltfBuilder::triangle().glbBytes();
  put32(glb, 12, 0x7ffffff0);  // JSON chunk length
  std::string path = dir.write("chunk.glb", glb);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "chunk 0", "past the end"});
}

TEST(GltfMalformed, GlbBinChunkTooShortForItsBuffer) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["buffers"][0]["byteLength"] = b.bin.size() + 64;  // claims more than the BIN chunk holds
  std::string path = dir.write("short-bin.glb", b.glbBytes());
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "byteLength"});
}

// ---- JSON ----------------------------------------------------------------------------------------

TEST(GltfMalformed, InvalidJson) {
  TempDir dir;
  std::string path = dir.write("broken.gltf", std::string("{\"asset\": {\"version\": \"2.0\"}, "));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "invalid JSON"});
}

TEST(GltfMalformed, DeeplyNestedJson) {
  TempDir dir;
  std::string deep = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + std::string(100000, '[') +
                     std::string(100000, ']') + "}";
  std::string path = dir.write("deep.gltf", deep);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "nests deeper than 64"});
}

TEST(GltfMalformed, WrongAssetVersion) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["asset"]["version"] = "1.0";
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "asset.version", "1.0"});
}

TEST(GltfMalformed, UnsupportedRequiredExtension) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "KHR_draco_mesh_compression"});
}

// ---- accessors, buffer views, indices ------------------------------------------------------------

TEST(GltfMalformed, AccessorOffsetPastItsBufferView) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["accessors"][0]["byteOffset"] = 4096;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "accessor 0", "POSITION", "buffer view 0"});
}

TEST(GltfMalformed, AccessorCountPastItsBufferView) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  for (int a = 0; a < 4; ++a) b.json["accessors"][size_t(a)]["count"] = 4;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "accessor 0", "needs bytes", "which has 36"});
}

TEST(GltfMalformed, BufferViewPastItsBuffer) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["bufferViews"][1]["byteLength"] = 1 << 20;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer view 1", "past the end of buffer 0"});
}

TEST(GltfMalformed, BufferViewOffsetOverflow) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["bufferViews"][0]["byteOffset"] = std::numeric_limits<uint64_t>::max() - 8;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer view 0"});
}

TEST(GltfMalformed, IndexNotBelowTheVertexCount) {
  TempDir dir;
  GltfBuilder b;
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const uint32_t indices[] = {0, 1, 7};
  b.addRootNode(b.addMesh(positions, {}, {}, indices));
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "mesh 0 primitive 0", "index 7", "vertex count 3"});
}

TEST(GltfMalformed, IndexCountNotAMultipleOfThree) {
  TempDir dir;
  GltfBuilder b;
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const uint32_t indices[] = {0, 1, 2, 0};
  b.addRootNode(b.addMesh(positions, {}, {}, indices));
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "not a multiple of 3"});
}

TEST(GltfMalformed, CountOfTwoToThe31InASmallBuffer) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["accessors"][0]["count"] = uint64_t(1) << 31;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "accessor 0", "needs bytes"});
}

// The triangle with its attributes turned into sparse accessors of 2^31 elements without a
// buffer view (legal: zeros plus one substituted value) and drawn as one non-indexed strip of
// 2^31 - 2 triangles. The counts cost the file nothing; only the loader's limits stand between
// them and a 100 GB allocation.
GltfBuilder hugeSparseStrip(bool withNormals) {
  GltfBuilder b = GltfBuilder::triangle();
  const uint32_t sparseIndex[] = {0};
  int indexView = b.json["accessors"][size_t(b.addIndices(sparseIndex))]["bufferView"];
  Json attributes = {{"POSITION", 0}};
  if (withNormals) attributes["NORMAL"] = 1;
  for (const auto& [name, accessorIndex] : attributes.items()) {
    Json& accessor = b.json["accessors"][accessorIndex.get<size_t>()];
    accessor["sparse"] = {{"count", 1},
                          {"indices", {{"bufferView", indexView}, {"componentType", 5125}}},
                          {"values", {{"bufferView", accessor["bufferView"]}}}};
    accessor.erase("bufferView");
    accessor["count"] = uint64_t(1) << 31;
  }
  Json& primitive = b.json["meshes"][0]["primitives"][0];
  primitive["attributes"] = attributes;
  primitive.erase("indices");
  primitive["mode"] = 5;
  return b;
}

TEST(GltfMalformed, CountOfTwoToThe31WithoutABufferIsRefusedBeforeAllocating) {
  TempDir dir;
  std::string path = hugeSparseStrip(/*withNormals=*/true).writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "bytes of vertices and indices", "limit"});
}

TEST(GltfMalformed, FlatShadedMeshOverFourBillionVertices) {
  TempDir dir;  // without normals: 3 vertices per triangle, 3 * (2^31 - 2) in all
  std::string path = hugeSparseStrip(/*withNormals=*/false).writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "mesh 0 has more than 4294967295 vertices"});
}

TEST(GltfMalformed, CountAboveFourBillion) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["accessors"][0]["count"] = uint64_t(1) << 40;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "accessor 0", "count 1099511627776"});
}

TEST(GltfMalformed, GeometryLimit) {
  TempDir dir;
  std::string path = GltfBuilder::triangle().writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path, {.maxGeometryBytes = 100}), kInvalid, {path, "over the limit of 100"});
}

TEST(GltfMalformed, WrongComponentType) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["accessors"][0]["componentType"] = 5123;  // UNSIGNED_SHORT positions need KHR_mesh_quantization
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "accessor 0", "UNSIGNED_SHORT", "expected FLOAT"});
}

TEST(GltfMalformed, MismatchedAttributeCounts) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["accessors"][1]["count"] = 2;  // NORMAL
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "NORMAL has 2 elements but POSITION has 3"});
}

std::string writeWithPosition(const TempDir& dir, float value, const std::string& name) {
  GltfBuilder b;
  const glm::vec3 positions[] = {{0, 0, 0}, {1, value, 0}, {0, 1, 0}};
  const uint32_t indices[] = {0, 1, 2};
  b.addRootNode(b.addMesh(positions, {}, {}, indices));
  b.json["accessors"][0].erase("min");
  b.json["accessors"][0].erase("max");
  return b.writeGltf(dir, name);
}

TEST(GltfMalformed, NanPosition) {
  TempDir dir;
  std::string path = writeWithPosition(dir, std::numeric_limits<float>::quiet_NaN(), "nan");
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "POSITION", "element 1 component 1", "not a finite"});
}

TEST(GltfMalformed, InfinitePosition) {
  TempDir dir;
  std::string path = writeWithPosition(dir, std::numeric_limits<float>::infinity(), "inf");
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "POSITION", "not a finite"});
}

TEST(GltfMalformed, PositionOverflowsUnderTheNodeTransform) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["scale"] = {1e38, 1e38, 1e38};
  b.json["nodes"][0]["translation"] = {3e38, 0, 0};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "not finite after the node transform"});
}

// ---- nodes and scenes ----------------------------------------------------------------------------

TEST(GltfMalformed, NodeCycle) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  // The root is inside the loop: a walk from the scene would never end.
  b.json["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {2}}}, {{"children", {0}}}};
  b.json["scenes"][0]["nodes"] = {0};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node cycle", "(each node is a child of the next)"});
}

TEST(GltfMalformed, NodeCycleUnreachableFromTheScene) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"].push_back({{"children", {2}}});
  b.json["nodes"].push_back({{"children", {1}}});
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node cycle"});
}

TEST(GltfMalformed, NodeIsItsOwnChild) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["children"] = {0};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node cycle", "node 0 is its own child"});
}

TEST(GltfMalformed, NodeWithTwoParents) {
  // A DAG would instance exponentially (each level doubling); glTF requires trees.
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"] = {{{"children", {1, 2}}}, {{"children", {3}}}, {{"children", {3}}}, {{"mesh", 0}}};
  b.json["scenes"][0]["nodes"] = {0};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node 3 has two parents"});
}

TEST(GltfMalformed, ChildThatDoesNotExist) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["children"] = {42};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node 0: child 42 does not exist"});
}

TEST(GltfMalformed, MeshThatDoesNotExist) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["mesh"] = 3;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node 0: mesh 3 does not exist"});
}

TEST(GltfMalformed, BadNodeMatrix) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["matrix"] = {1, 0, 0, 0, 1};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "node 0", "matrix has 5 numbers, expected 16"});
}

TEST(GltfMalformed, EmptyScene) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["scenes"][0]["nodes"] = Json::array();
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "nothing to draw"});
}

TEST(GltfMalformed, NoMeshesAtAll) {
  TempDir dir;
  std::string path = dir.write("bare.gltf", std::string(R"({"asset": {"version": "2.0"}})"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "nothing to draw"});
}

TEST(GltfMalformed, DefaultSceneThatDoesNotExist) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["scene"] = 5;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "default scene 5 does not exist"});
}

// ---- primitives that are not triangles -----------------------------------------------------------

TEST(GltfMalformed, LinesAreSkippedWithAWarning) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  Json lines = b.json["meshes"][0]["primitives"][0];
  lines["mode"] = 1;
  b.json["meshes"][0]["primitives"].push_back(lines);
  std::string path = b.writeGltf(dir);
  std::vector<std::string> warnings;
  Scene scene = loadGltfScene(path, {.warnings = &warnings});
  EXPECT_EQ(scene.indices.size(), 3u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("mesh 0 primitive 1: mode LINES is not triangles; skipped"), std::string::npos)
      << warnings[0];
}

TEST(GltfMalformed, OnlyPointsIsNothingToDraw) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["meshes"][0]["primitives"][0]["mode"] = 0;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "nothing to draw"});
}

TEST(GltfMalformed, InvalidMode) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["meshes"][0]["primitives"][0]["mode"] = 9;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "invalid mode 9"});
}

// ---- URIs: only relative paths inside the folder and data: URIs ----------------------------------

TEST(GltfMalformed, BufferUriEscapingTheFolder) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  dir.write("outside.bin", b.bin);
  std::string path = dir.write("scenes/up.gltf", b.gltfText("../outside.bin"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer 0", "'../outside.bin'", "escapes the scene folder"});
}

TEST(GltfMalformed, PercentEncodedDotDot) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  dir.write("outside.bin", b.bin);
  std::string path = dir.write("scenes/up.gltf", b.gltfText("%2e%2e/outside.bin"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer 0", "escapes the scene folder"});
}

TEST(GltfMalformed, DotDotThatStaysInsideIsFine) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  dir.write("scenes/data/tri.bin", b.bin);
  std::string path = dir.write("scenes/tri.gltf", b.gltfText("data/../data/tri.bin"));
  EXPECT_EQ(loadGltfScene(path).indices.size(), 3u);
}

TEST(GltfMalformed, AbsoluteBufferUri) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string bin = dir.write("abs.bin", b.bin);
  std::string path = dir.write("abs.gltf", b.gltfText(bin));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer 0", "is an absolute path"});
}

TEST(GltfMalformed, FileSchemeUri) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string path = dir.write("scheme.gltf", b.gltfText("file:///etc/passwd"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer 0", "scheme"});
}

TEST(GltfMalformed, ImageUriEscapingTheFolder) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["images"] = {{{"uri", "../../../../../../etc/hostname"}}};
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "image 0", "escapes the scene folder"});
}

TEST(GltfMalformed, SymlinkOutOfTheFolder) {
  TempDir outside, dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string target = outside.write("secret.bin", b.bin);
  std::filesystem::create_symlink(target, dir.path() / "link.bin");
  std::string path = dir.write("link.gltf", b.gltfText("link.bin"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "resolves outside the scene folder"});
}

TEST(GltfMalformed, UnsupportedDataUri) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string path = dir.write("data.gltf", b.gltfText("data:text/html,<b>hi</b>"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "buffer 0", "unsupported data URI"});
}

TEST(GltfMalformed, MissingBufferFile) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string path = dir.write("nobin.gltf", b.gltfText("missing.bin"));
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "missing.bin"});
}

TEST(GltfMalformed, ExternalUriFromMemoryWithoutAFolder) {
  GltfBuilder b = GltfBuilder::triangle();
  std::string text = b.gltfText("scene.bin");
  EXPECT_UNILIGHT_ERROR(loadGltfSceneFromMemory(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
                                                "memory.gltf", GltfFormat::Text),
                        kInvalid, {"memory.gltf", "buffer 0", "loaded from memory without a folder"});
}

// ---- textures ------------------------------------------------------------------------------------

using testing::texturedTriangle;

TEST(GltfMalformed, MissingTexture) {
  TempDir dir;
  std::string path = texturedTriangle("nowhere.png").writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid,
                        {path, "material 0 baseColorTexture", "'nowhere.png'", "missing or could not be read"});
}

TEST(GltfMalformed, TextureThatIsNotAnImage) {
  TempDir dir;
  dir.write("text.png", std::string("this is not a picture"));
  std::string path = texturedTriangle("text.png").writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "'text.png'", "not a PNG or JPEG"});
}

TEST(GltfMalformed, UndecodablePng) {
  TempDir dir;
  std::vector<uint8_t> rgba(16 * 16 * 4, 200);
  std::vector<uint8_t> png = testing::makePng(16, 16, rgba);
  png.resize(png.size() - 20);  // header intact, image data cut
  for (size_t i = 40; i < png.size(); ++i) png[i] ^= 0x5a;
  dir.write("broken.png", png);
  std::string path = texturedTriangle("broken.png").writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "'broken.png'", "cannot decode"});
}

TEST(GltfMalformed, TextureLargerThanTheLimit) {
  TempDir dir;
  std::vector<uint8_t> rgba(64 * 8 * 4, 255);
  dir.write("wide.png", testing::makePng(64, 8, rgba));
  std::string path = texturedTriangle("wide.png").writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path, {.maxTextureSize = 32}), kInvalid,
                        {path, "'wide.png'", "64x8", "maximum texture size 32"});
  EXPECT_EQ(loadGltfScene(path, {.maxTextureSize = 64}).textures.size(), 3u);
}

TEST(GltfMalformed, TextureThatDoesNotExist) {
  TempDir dir;
  GltfBuilder b = texturedTriangle("x.png");
  b.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 4;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "texture 4 does not exist"});
}

TEST(GltfMalformed, ImageBufferViewOutsideItsBuffer) {
  // tinygltf 2.7 slices such an image out of the buffer unchecked; the pre-check must stop it.
  TempDir dir;
  GltfBuilder b = texturedTriangle("unused");
  b.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 1 << 30}});
  b.json["images"] = {{{"bufferView", b.json["bufferViews"].size() - 1}, {"mimeType", "image/png"}}};
  std::string path = b.writeGlb(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "past the end of buffer 0"});
}

// ---- the file itself -----------------------------------------------------------------------------

TEST(GltfMalformed, MissingFileIsAnIoError) {
  TempDir dir;
  std::string path = (dir.path() / "absent.gltf").string();
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), ErrorKind::Io, {path});
}

TEST(GltfMalformed, DirectoryIsAnIoError) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "folder.glb");
  std::string path = (dir.path() / "folder.glb").string();
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), ErrorKind::Io, {path, "not a regular file"});
}

TEST(GltfMalformed, FileLargerThanTheLimit) {
  TempDir dir;
  std::string path = GltfBuilder::triangle().writeGlb(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path, {.maxFileBytes = 64}), kInvalid, {path, "more than the limit of 64"});
}

TEST(GltfMalformed, GarbageAsBothFormats) {
  std::vector<uint8_t> garbage(4096);
  for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = uint8_t(i * 2654435761u >> 13);
  for (GltfFormat format : {GltfFormat::Binary, GltfFormat::Text, GltfFormat::Detect})
    EXPECT_UNILIGHT_ERROR(loadGltfSceneFromMemory(garbage, "garbage", format), kInvalid, {"garbage: "});
}

}  // namespace
}  // namespace unilight
