// glTF 2.0 -> unilight::Scene. The story of one load:
//   1. read the file (size-capped), split a .glb into its chunks and check the JSON before tinygltf
//      sees it (nesting, URIs, buffer-view ranges: gltf_prevalidate.h);
//   2. tinygltf parses, with filesystem callbacks that open nothing outside the scene's folder and
//      an image callback that only keeps the encoded bytes;
//   3. check the node graph (trees, no cycles), pick the scene, walk its nodes once to get every
//      node's world transform;
//   4. count what flattening will allocate and refuse it past the limits, before reading any
//      vertex;
//   5. bake each mesh instance into world space, then split each material's triangles into
//      chunks; decode the textures the materials use; camera and lights last.
// docs/gltf-loader.md lists what is supported, skipped with a warning, or refused.
#include "unilight/loaders.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "core/loaders/accessors.h"
#include "core/loaders/chunking.h"
#include "core/loaders/file_access.h"
#include "core/loaders/gltf_prevalidate.h"
#include "core/loaders/loader_util.h"
#include "core/loaders/tangents.h"
#include "core/loaders/textures.h"
#include "unilight/error.h"

namespace unilight {

namespace {

using namespace loaders;
namespace fs = std::filesystem;

// Extensions a file may require: the ones this loader implements.
constexpr const char* kSupportedRequiredExtensions[] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};

// Warnings are capped so that a file with a million line primitives does not make a million
// strings.
class Warnings {
 public:
  Warnings(std::vector<std::string>* out, const std::string& fileName) : out_(out), fileName_(fileName) {}
  ~Warnings() {
    try {
      if (out_ && dropped_ > 0) warnFile(out_, fileName_, fmt::format("... and {} more warnings", dropped_));
    } catch (...) {  // may run while an Error unwinds; a lost summary line is better than terminate
    }
  }
  void add(const std::string& what) {
    if (!out_) return;
    if (count_++ < kMaxWarnings) warnFile(out_, fileName_, what);
    else ++dropped_;
  }

 private:
  static constexpr size_t kMaxWarnings = 64;
  std::vector<std::string>* out_;
  const std::string& fileName_;
  size_t count_ = 0;
  size_t dropped_ = 0;
};

// ---- 2. tinygltf with guarded file access ------------------------------------------------------

// The state behind tinygltf's filesystem callbacks. tinygltf looks a URI up as
// "<folder>/<uri>" and then as "./<uri>"; only the first can be the scene's file. Each file is
// opened once, beneath the folder's descriptor, when tinygltf asks whether it exists; the bytes
// read from that descriptor are what ReadWholeFile then returns, so no path is checked and opened
// again by name. A path that would resolve outside the folder is an error, not a missing file.
struct GuardedFs {
  SceneFolder folder;
  uint64_t maxFileBytes = 0;
  std::string refused;  // the first path in the folder refused because it resolves outside it
  std::map<std::string, SceneFolder::Read> opened;  // by the path tinygltf asked for
};

// The part of `path` below the folder, or nullopt when tinygltf built it from another search path.
std::optional<std::string> relativeToFolder(const GuardedFs& guard, const std::string& path) {
  const std::string prefix = guard.folder.root().string() + "/";
  if (guard.folder.empty() || path.rfind(prefix, 0) != 0) return std::nullopt;  // "./<uri>": never ours
  return path.substr(prefix.size());
}

SceneFolder::Read& openOnce(GuardedFs& guard, const std::string& path, const std::string& relative) {
  auto it = guard.opened.find(path);
  if (it == guard.opened.end()) it = guard.opened.emplace(path, guard.folder.readBeneath(relative, guard.maxFileBytes)).first;
  if (it->second.status == SceneFolder::Status::Outside && guard.refused.empty()) guard.refused = path;
  return it->second;
}

bool guardedFileExists(const std::string& path, void* user) {
  auto* guard = static_cast<GuardedFs*>(user);
  std::optional<std::string> relative = relativeToFolder(*guard, path);
  if (!relative) return false;
  SceneFolder::Status status = openOnce(*guard, path, *relative).status;
  // A file that exists but cannot be used is "found", so that ReadWholeFile reports why.
  return status == SceneFolder::Status::Ok || status == SceneFolder::Status::Failed;
}

std::string identityExpandFilePath(const std::string& path, void*) { return path; }

bool guardedReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                          void* user) {
  auto* guard = static_cast<GuardedFs*>(user);
  std::optional<std::string> relative = relativeToFolder(*guard, path);
  if (!relative) {
    if (err) *err = "outside the scene folder";
    return false;
  }
  SceneFolder::Read& read = openOnce(*guard, path, *relative);
  if (read.status != SceneFolder::Status::Ok) {
    if (err) *err = read.status == SceneFolder::Status::Failed ? read.error : "cannot be opened inside the scene folder";
    return false;
  }
  // Handed over, not copied: a second request for the same file (two images, one file) opens it
  // again, beneath the folder and checked the same way.
  *out = std::move(read.bytes);
  guard->opened.erase(path);
  return true;
}

bool refuseWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "the loader never writes files";
  return false;
}

// Keeps an image's encoded bytes; decoding waits until we know the image is used, by what, and
// has checked its size (textures.h).
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  image->image.clear();
  if (bytes && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// tinygltf's message on one line, short and printable: it quotes URIs and names from the file,
// of any length and with any bytes (a terminal escape in a URI would reach the user's terminal).
std::string oneLine(std::string text) {
  constexpr size_t kMaxChars = 400;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::string joined;
  for (char c : text) {
    if (c == '\n') joined += "; ";
    else joined += c;
  }
  std::string out = printableText(joined.substr(0, kMaxChars));
  if (joined.size() > kMaxChars) out += "...";
  return out;
}

tinygltf::Model parseWithTinygltf(std::span<const uint8_t> bytes, bool binary, const std::string& fileName,
                                  const std::string& baseDir, const GltfLoadOptions& options,
                                  Warnings& warnings) {
  GuardedFs guard{baseDir.empty() ? SceneFolder() : SceneFolder(baseDir), options.maxFileBytes, {}, {}};
  tinygltf::TinyGLTF gltf;
  gltf.SetFsCallbacks({&guardedFileExists, &identityExpandFilePath, &guardedReadWholeFile,
                       &refuseWriteWholeFile, &guard});
  gltf.SetImageLoader(&keepEncodedImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  std::string folder = guard.folder.root().string();
  try {
    if (binary)
      ok = gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), folder);
    else
      ok = gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                    unsigned(bytes.size()), folder);
  } catch (const std::exception& e) {
    failFile(fileName, fmt::format("tinygltf: {}", e.what()));
  }
  if (!guard.refused.empty())
    failFile(fileName, fmt::format("refused to open {}: it resolves outside the scene folder {}",
                                   quoteForMessage(guard.refused), quoteForMessage(folder)));
  if (!ok) failFile(fileName, fmt::format("tinygltf: {}", oneLine(err)));
  if (!err.empty()) warnings.add(fmt::format("tinygltf: {}", oneLine(err)));
  if (!warn.empty()) warnings.add(fmt::format("tinygltf: {}", oneLine(warn)));
  return model;
}

// ---- 3. the node graph ---------------------------------------------------------------------------

void checkAssetAndExtensions(const tinygltf::Model& model, const std::string& fileName) {
  if (model.asset.version.rfind("2.", 0) != 0)
    failFile(fileName, fmt::format("asset.version is {}; only glTF 2.x is supported",
                                   quoteForMessage(model.asset.version)));
  if (!model.asset.minVersion.empty() && model.asset.minVersion != "2.0")
    failFile(fileName, fmt::format("asset.minVersion is {}; only 2.0 is supported",
                                   quoteForMessage(model.asset.minVersion)));
  for (const std::string& extension : model.extensionsRequired) {
    bool supported = std::any_of(std::begin(kSupportedRequiredExtensions),
                                 std::end(kSupportedRequiredExtensions),
                                 [&](const char* name) { return extension == name; });
    if (!supported)
      failFile(fileName, fmt::format("requires extension {}, which the loader does not support",
                                     quoteForMessage(extension)));
  }
}

// glTF nodes form disjoint strict trees: every child index exists, no node has two parents and
// no chain of parents loops. Checked here, in O(nodes), before anything walks the hierarchy.
std::vector<int> checkNodeForest(const tinygltf::Model& model, const std::string& fileName) {
  const size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i) {
    for (int child : model.nodes[i].children) {
      if (child < 0 || size_t(child) >= n)
        failFile(fileName, fmt::format("node {}: child {} does not exist ({} nodes)", i, child, n));
      if (size_t(child) == i) failFile(fileName, fmt::format("node cycle: node {} is its own child", i));
      if (parent[size_t(child)] != -1)
        failFile(fileName, fmt::format("node {} has two parents, nodes {} and {}; glTF nodes must "
                                       "form trees", child, parent[size_t(child)], i));
      parent[size_t(child)] = int(i);
    }
  }
  // With one parent each, a cycle is a chain of parents that comes back to a node on the chain.
  enum : uint8_t { kUnvisited, kOnChain, kDone };
  std::vector<uint8_t> state(n, kUnvisited);
  std::vector<int> chain;
  for (size_t start = 0; start < n; ++start) {
    chain.clear();
    int v = int(start);
    while (v != -1 && state[size_t(v)] == kUnvisited) {
      state[size_t(v)] = kOnChain;
      chain.push_back(v);
      v = parent[size_t(v)];
    }
    if (v != -1 && state[size_t(v)] == kOnChain) {
      // chain runs child -> parent; the loop is its tail from v, which leads back to v.
      std::string loop;
      for (auto it = std::find(chain.begin(), chain.end(), v); it != chain.end(); ++it)
        loop += fmt::format("{} -> ", *it);
      failFile(fileName, fmt::format("node cycle: {}{} (each node is a child of the next)", loop, v));
    }
    for (int u : chain) state[size_t(u)] = kDone;
  }
  return parent;
}

std::vector<int> sceneRoots(const tinygltf::Model& model, const std::vector<int>& parent,
                            const std::string& fileName, Warnings& warnings) {
  std::vector<int> roots;
  if (model.scenes.empty()) {
    if (model.defaultScene >= 0)
      failFile(fileName, fmt::format("scene {} is the default but the file has no scenes", model.defaultScene));
    for (size_t i = 0; i < parent.size(); ++i)
      if (parent[i] == -1) roots.push_back(int(i));
    if (!roots.empty()) warnings.add("the file has no scenes; drawing every root node");
    return roots;
  }
  int sceneIndex = model.defaultScene < 0 ? 0 : model.defaultScene;
  if (size_t(sceneIndex) >= model.scenes.size())
    failFile(fileName, fmt::format("the default scene {} does not exist ({} scenes)", sceneIndex,
                                   model.scenes.size()));
  if (model.defaultScene < 0 && model.scenes.size() > 1)
    warnings.add(fmt::format("no default scene among {}; loading scene 0", model.scenes.size()));
  std::vector<bool> listed(parent.size(), false);
  for (int root : model.scenes[size_t(sceneIndex)].nodes) {
    if (root < 0 || size_t(root) >= parent.size())
      failFile(fileName, fmt::format("scene {}: node {} does not exist ({} nodes)", sceneIndex, root,
                                     parent.size()));
    if (parent[size_t(root)] != -1)
      failFile(fileName, fmt::format("scene {} lists node {} as a root, but it is a child of node {}",
                                     sceneIndex, root, parent[size_t(root)]));
    if (listed[size_t(root)])
      failFile(fileName, fmt::format("scene {} lists node {} twice", sceneIndex, root));
    listed[size_t(root)] = true;
    roots.push_back(root);
  }
  return roots;
}

bool allFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// worldFromParent-relative transform of one node: its matrix, or T * R * S.
glm::dmat4 parentFromNode(const tinygltf::Node& node, size_t index, const std::string& fileName) {
  auto fail = [&](const std::string& what) { failFile(fileName, fmt::format("node {}: {}", index, what)); };
  auto checkSize = [&](const std::vector<double>& values, size_t expected, const char* name) {
    if (!values.empty() && values.size() != expected)
      fail(fmt::format("{} has {} numbers, expected {}", name, values.size(), expected));
    if (!allFinite(values)) fail(fmt::format("{} is not finite", name));
  };
  checkSize(node.matrix, 16, "matrix");
  checkSize(node.translation, 3, "translation");
  checkSize(node.rotation, 4, "rotation");
  checkSize(node.scale, 3, "scale");
  if (!node.matrix.empty()) return glm::make_mat4(node.matrix.data());  // column-major, as glTF
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) m = glm::translate(m, glm::make_vec3(node.translation.data()));
  if (!node.rotation.empty()) {
    const auto& r = node.rotation;  // glTF order: x, y, z, w
    glm::dquat q(r[3], r[0], r[1], r[2]);
    double length = glm::length(q);
    if (!(length > 1e-12)) fail("rotation is a zero quaternion");
    m *= glm::mat4_cast(q / length);
  }
  if (!node.scale.empty()) m = glm::scale(m, glm::make_vec3(node.scale.data()));
  return m;
}

struct NodeInstance {
  int node;
  glm::dmat4 worldFromNode;
};

// Every node of the scene with its world transform, depth-first in file order (so "the first
// camera" is the one a reader of the file would see first).
std::vector<NodeInstance> walkNodes(const tinygltf::Model& model, const std::vector<int>& roots,
                                    const std::string& fileName) {
  std::vector<NodeInstance> out;
  std::vector<NodeInstance> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    NodeInstance top = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[size_t(top.node)];
    top.worldFromNode = top.worldFromNode * parentFromNode(node, size_t(top.node), fileName);
    out.push_back(top);
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
      stack.push_back({*child, top.worldFromNode});
  }
  return out;
}

// ---- 4. what flattening will allocate ------------------------------------------------------------

// One primitive as the loader will draw it, from checks that read no vertex data.
struct PrimitivePlan {
  bool drawable = false;
  int mode = TINYGLTF_MODE_TRIANGLES;
  int position = -1, normal = -1, tangent = -1, texcoord = -1, indices = -1;
  uint64_t vertexCount = 0;   // in the file
  uint64_t indexCount = 0;    // in the file (the vertex count when not indexed)
  uint64_t triangleCount = 0;
  uint64_t outputVertices = 0;  // per instance: vertexCount, or 3 per triangle for flat normals
  int material = -1;
};

struct MeshPlan {
  std::vector<PrimitivePlan> primitives;
  uint64_t outputVertices = 0, outputIndices = 0;  // per instance, over drawable primitives
};

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

PrimitivePlan planPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                            const std::string& where, const AccessorReader& reader,
                            const std::string& fileName, Warnings& warnings) {
  PrimitivePlan plan;
  plan.mode = primitive.mode;
  if (plan.mode < TINYGLTF_MODE_POINTS || plan.mode > TINYGLTF_MODE_TRIANGLE_FAN)
    failFile(fileName, fmt::format("{}: invalid mode {}", where, plan.mode));
  if (plan.mode < TINYGLTF_MODE_TRIANGLES) {
    warnings.add(fmt::format("{}: mode {} is not triangles; skipped", where, modeName(plan.mode)));
    return plan;
  }
  auto attribute = [&](const char* name) {
    auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
  };
  plan.position = attribute("POSITION");
  if (plan.position < 0) {
    warnings.add(fmt::format("{}: no POSITION; skipped", where));
    return plan;
  }
  plan.vertexCount = reader.check(plan.position, AccessorUse::Position, where + " POSITION");
  auto sameCount = [&](int accessor, AccessorUse use, const char* name) {
    if (accessor < 0) return;
    uint64_t count = reader.check(accessor, use, fmt::format("{} {}", where, name));
    if (count != plan.vertexCount)
      failFile(fileName, fmt::format("{}: {} has {} elements but POSITION has {}", where, name, count,
                                     plan.vertexCount));
  };
  plan.normal = attribute("NORMAL");
  plan.tangent = attribute("TANGENT");
  plan.texcoord = attribute("TEXCOORD_0");
  sameCount(plan.normal, AccessorUse::Normal, "NORMAL");
  sameCount(plan.tangent, AccessorUse::Tangent, "TANGENT");
  sameCount(plan.texcoord, AccessorUse::TexCoord, "TEXCOORD_0");
  plan.indices = primitive.indices;
  plan.indexCount = plan.indices >= 0 ? reader.check(plan.indices, AccessorUse::Indices, where + " indices")
                                      : plan.vertexCount;
  if (plan.mode == TINYGLTF_MODE_TRIANGLES) {
    if (plan.indexCount % 3 != 0)
      failFile(fileName, fmt::format("{}: {} {} for TRIANGLES, not a multiple of 3", where,
                                     plan.indexCount, plan.indices >= 0 ? "indices" : "vertices"));
    plan.triangleCount = plan.indexCount / 3;
  } else {
    plan.triangleCount = plan.indexCount >= 3 ? plan.indexCount - 2 : 0;
  }
  if (plan.triangleCount == 0) {
    warnings.add(fmt::format("{}: no triangles; skipped", where));
    return plan;
  }
  if (primitive.material < -1 || primitive.material >= int(model.materials.size()))
    failFile(fileName, fmt::format("{}: material {} does not exist ({} materials)", where,
                                   primitive.material, model.materials.size()));
  plan.material = primitive.material;
  // glTF: without normals, flat shading; each triangle gets its own three vertices.
  plan.outputVertices = plan.normal >= 0 ? plan.vertexCount : 3 * plan.triangleCount;
  plan.drawable = true;
  return plan;
}

std::vector<MeshPlan> planMeshes(const tinygltf::Model& model, const AccessorReader& reader,
                                 const std::string& fileName, Warnings& warnings) {
  std::vector<MeshPlan> plans(model.meshes.size());
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& primitives = model.meshes[m].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      PrimitivePlan plan = planPrimitive(model, primitives[p], fmt::format("mesh {} primitive {}", m, p),
                                         reader, fileName, warnings);
      if (plan.drawable) {
        plans[m].outputVertices += plan.outputVertices;  // < 2^33 per primitive: no overflow soon
        plans[m].outputIndices += 3 * plan.triangleCount;
        if (plans[m].outputVertices > kMaxAccessorCount || plans[m].outputIndices > 3 * kMaxAccessorCount)
          failFile(fileName, fmt::format("mesh {} has more than {} vertices", m, kMaxAccessorCount));
      }
      plans[m].primitives.push_back(plan);
    }
  }
  return plans;
}

// Refuses, before anything is read, a scene whose flattened vertices and indices would pass the
// limits. Each step adds less than 2^39 to a total kept under the limit, so nothing overflows.
void checkGeometryBudget(const tinygltf::Model& model, const std::vector<NodeInstance>& nodes,
                         const std::vector<MeshPlan>& plans, const GltfLoadOptions& options,
                         const std::string& fileName) {
  uint64_t vertices = 0, indices = 0;
  for (const NodeInstance& instance : nodes) {
    int mesh = model.nodes[size_t(instance.node)].mesh;
    if (mesh < 0) continue;
    vertices += plans[size_t(mesh)].outputVertices;
    indices += plans[size_t(mesh)].outputIndices;
    uint64_t bytes = vertices * sizeof(Vertex) + indices * sizeof(uint32_t);
    if (bytes > options.maxGeometryBytes)
      failFile(fileName, fmt::format("the flattened scene needs at least {} bytes of vertices and "
                                     "indices (at node {}), over the limit of {} bytes",
                                     bytes, instance.node, options.maxGeometryBytes));
    if (vertices > kMaxAccessorCount || indices > kMaxAccessorCount)
      failFile(fileName, fmt::format("the flattened scene has more than {} vertices or indices",
                                     kMaxAccessorCount));
  }
}

// ---- 5. flattening -------------------------------------------------------------------------------

// A primitive's data as in the file (object space), read once however many nodes instance it.
struct PrimitiveData {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> tangents;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> triangles;  // 3 per triangle, strips and fans unrolled
};

template <typename Vec, int N>
std::vector<Vec> toVectors(const std::vector<float>& floats) {
  std::vector<Vec> out(floats.size() / N);
  for (size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < N; ++c) out[i][c] = floats[i * N + size_t(c)];
  return out;
}

PrimitiveData readPrimitive(const PrimitivePlan& plan, const AccessorReader& reader,
                            const std::string& where, const std::string& fileName) {
  PrimitiveData data;
  data.positions = toVectors<glm::vec3, 3>(reader.readFloats(plan.position, AccessorUse::Position, where + " POSITION"));
  if (plan.normal >= 0)
    data.normals = toVectors<glm::vec3, 3>(reader.readFloats(plan.normal, AccessorUse::Normal, where + " NORMAL"));
  if (plan.tangent >= 0)
    data.tangents = toVectors<glm::vec4, 4>(reader.readFloats(plan.tangent, AccessorUse::Tangent, where + " TANGENT"));
  if (plan.texcoord >= 0)
    data.uvs = toVectors<glm::vec2, 2>(reader.readFloats(plan.texcoord, AccessorUse::TexCoord, where + " TEXCOORD_0"));
  std::vector<uint32_t> indices;
  if (plan.indices >= 0) {
    indices = reader.readIndices(plan.indices, where + " indices");
    for (size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= plan.vertexCount)
        failFile(fileName, fmt::format("{}: index {} (element {} of accessor {}) is not below the "
                                       "vertex count {}", where, indices[i], i, plan.indices,
                                       plan.vertexCount));
  } else {
    indices.resize(size_t(plan.vertexCount));
    for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
  }
  data.triangles.reserve(size_t(3 * plan.triangleCount));
  for (uint64_t t = 0; t < plan.triangleCount; ++t) {
    size_t i = size_t(t);
    if (plan.mode == TINYGLTF_MODE_TRIANGLES) {
      data.triangles.insert(data.triangles.end(), {indices[3 * i], indices[3 * i + 1], indices[3 * i + 2]});
    } else if (plan.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // glTF: triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}), keeping the winding alternating right.
      data.triangles.insert(data.triangles.end(),
                            {indices[i], indices[i + 1 + i % 2], indices[i + 2 - i % 2]});
    } else {  // TRIANGLE_FAN: (v_{i+1}, v_{i+2}, v_0)
      data.triangles.insert(data.triangles.end(), {indices[i + 1], indices[i + 2], indices[0]});
    }
  }
  return data;
}

struct MaterialSlots {
  std::map<int, uint32_t> sceneIndexOf;  // glTF material (-1: none) -> Scene::materials index
  std::vector<int> gltfIndexOf;          // the reverse
  std::vector<std::vector<uint32_t>> triangles;  // per scene material, 3 vertex indices each

  uint32_t slot(int gltfMaterial) {
    auto [it, inserted] = sceneIndexOf.emplace(gltfMaterial, uint32_t(gltfIndexOf.size()));
    if (inserted) {
      gltfIndexOf.push_back(gltfMaterial);
      triangles.emplace_back();
    }
    return it->second;
  }
};

// Bakes one instance of a primitive into world space and appends it to the scene's vertices and
// its material's triangle list.
void appendInstance(const PrimitiveData& data, const glm::dmat4& worldFromObject,
                    const std::string& where, const GltfLoadOptions& options, const std::string& fileName,
                    Scene& scene, std::vector<uint32_t>& materialTriangles) {
  // In double precision, then narrowed: a file's transform may overflow float on the way.
  const glm::dmat3 linear(worldFromObject);
  const double det = glm::determinant(linear);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
  // A mirroring transform turns counter-clockwise triangles clockwise and flips the bitangent.
  const bool mirrored = det < 0.0;
  const bool flat = data.normals.empty();
  const bool fileTangents = !data.tangents.empty() && !options.ignoreFileTangents;
  // A unit float vector from a double one, or zero when it has no direction (repaired later).
  auto unit = [](const glm::dvec3& v) {
    double length = glm::length(v);
    return length > 0.0 && std::isfinite(length) ? glm::vec3(v / length) : glm::vec3(0.0f);
  };

  // The instance's vertices: as in the file, or one per triangle corner for flat shading.
  std::vector<uint32_t> source;  // file vertex of each output vertex
  std::vector<uint32_t> triangles;
  if (flat) {
    source.resize(data.triangles.size());
    triangles.resize(data.triangles.size());
    for (size_t i = 0; i < data.triangles.size(); ++i) {
      source[i] = data.triangles[i];
      triangles[i] = uint32_t(i);
    }
  } else {
    source.resize(data.positions.size());
    for (size_t i = 0; i < source.size(); ++i) source[i] = uint32_t(i);
    triangles = data.triangles;
  }
  if (mirrored)
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) std::swap(triangles[t + 1], triangles[t + 2]);

  const size_t count = source.size();
  std::vector<glm::vec3> positions(count), normals(count);
  std::vector<glm::vec2> uvs;
  for (size_t i = 0; i < count; ++i) {
    positions[i] = narrowToFloat(glm::dvec3(worldFromObject * glm::dvec4(glm::dvec3(data.positions[source[i]]), 1.0)));
    if (!isFinite(positions[i]))
      failFile(fileName, fmt::format("{}: vertex {} is not finite after the node transform", where, source[i]));
  }
  if (flat) {
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
      glm::dvec3 p0(positions[triangles[t]]), p1(positions[triangles[t + 1]]), p2(positions[triangles[t + 2]]);
      glm::vec3 n = unit(glm::cross(p1 - p0, p2 - p0));
      for (int k = 0; k < 3; ++k) normals[triangles[t + size_t(k)]] = n;
    }
  } else {
    for (size_t i = 0; i < count; ++i) normals[i] = unit(normalMatrix * glm::dvec3(data.normals[source[i]]));
  }
  repairNormals(positions, triangles, normals);  // normalizes; rebuilds zero-length ones
  if (!data.uvs.empty()) {
    uvs.resize(count);
    for (size_t i = 0; i < count; ++i) uvs[i] = data.uvs[source[i]];
  }
  std::vector<glm::vec4> tangents(count);
  if (fileTangents) {
    for (size_t i = 0; i < count; ++i) {
      glm::vec4 t = data.tangents[source[i]];
      glm::dvec3 n(normals[i]);
      glm::dvec3 xyz = linear * glm::dvec3(t);
      glm::vec3 tangent = unit(xyz - n * glm::dot(n, xyz));  // re-orthonormalized against the normal
      if (tangent == glm::vec3(0.0f)) tangent = anyPerpendicular(normals[i]);
      float w = (t.w < 0.0f ? -1.0f : 1.0f) * (mirrored ? -1.0f : 1.0f);
      tangents[i] = glm::vec4(tangent, w);
    }
  } else {
    computeTangents(positions, normals, uvs, triangles, tangents);
  }

  const auto base = uint32_t(scene.vertices.size());
  for (size_t i = 0; i < count; ++i)
    scene.vertices.push_back({positions[i], normals[i], tangents[i], uvs.empty() ? glm::vec2(0.0f) : uvs[i]});
  for (uint32_t index : triangles) materialTriangles.push_back(base + index);
}

// ---- 5b. materials and textures ------------------------------------------------------------------

class TextureCache {
 public:
  TextureCache(const tinygltf::Model& model, const GltfLoadOptions& options, const std::string& fileName,
               Scene& scene)
      : model_(model), options_(options), fileName_(fileName), scene_(scene),
        bytesLeft_(options.maxTextureBytes) {}

  // The scene texture for glTF texture `index` used as `kind` by `where`.
  uint32_t get(int index, TextureKind kind, const std::string& where) {
    if (index < 0 || size_t(index) >= model_.textures.size())
      failFile(fileName_, fmt::format("{}: texture {} does not exist ({} textures)", where, index,
                                      model_.textures.size()));
    const int sampler = model_.textures[size_t(index)].sampler;  // -1: none (repeat, linear)
    if (sampler < -1 || sampler >= int(model_.samplers.size()))
      failFile(fileName_, fmt::format("{}: texture {}: sampler {} does not exist ({} samplers)", where, index,
                                      sampler, model_.samplers.size()));
    int image = model_.textures[size_t(index)].source;
    if (image < 0 || size_t(image) >= model_.images.size())
      failFile(fileName_, fmt::format("{}: texture {} has no image (source {}; {} images)", where, index,
                                      image, model_.images.size()));
    auto key = std::make_pair(image, kind);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    const tinygltf::Image& source = model_.images[size_t(image)];
    std::string what = fmt::format("{}: texture {} (image {}{})", where, index, image,
                                   source.uri.empty() ? "" : " " + quoteForMessage(source.uri));
    Texture texture = decodeTexture(source.image, kind, options_.maxTextureSize, bytesLeft_, fileName_, what);
    auto sceneIndex = uint32_t(scene_.textures.size());
    scene_.textures.push_back(std::move(texture));
    cache_.emplace(key, sceneIndex);
    return sceneIndex;
  }

 private:
  const tinygltf::Model& model_;
  const GltfLoadOptions& options_;
  const std::string& fileName_;
  Scene& scene_;
  uint64_t bytesLeft_;
  std::map<std::pair<int, TextureKind>, uint32_t> cache_;
};

Material convertMaterial(const tinygltf::Model& model, int index, TextureCache& textures,
                         const std::string& fileName, Warnings& warnings) {
  Material material;
  if (index < 0) {
    // glTF's default material (section 3.9.1): metallic and rough, single-sided.
    material.name = "default";
    material.metallicFactor = 1.0f;
    material.roughnessFactor = 1.0f;
    material.doubleSided = false;
    return material;
  }
  const tinygltf::Material& source = model.materials[size_t(index)];
  const std::string where = fmt::format("material {}", index);
  material.name = source.name;
  const auto& factor = source.pbrMetallicRoughness.baseColorFactor;
  if (factor.size() != 4 || !allFinite(factor))
    failFile(fileName, fmt::format("{}: baseColorFactor must be 4 finite numbers", where));
  for (int c = 0; c < 4; ++c) material.baseColorFactor[c] = float(std::clamp(factor[size_t(c)], 0.0, 1.0));
  const tinygltf::TextureInfo& baseColor = source.pbrMetallicRoughness.baseColorTexture;
  if (baseColor.index >= 0) {
    material.baseColorTexture = textures.get(baseColor.index, TextureKind::Color, where + " baseColorTexture");
    if (baseColor.texCoord != 0)
      warnings.add(fmt::format("{}: baseColorTexture uses TEXCOORD_{}; TEXCOORD_0 is used", where, baseColor.texCoord));
  }
  const tinygltf::NormalTextureInfo& normal = source.normalTexture;
  if (normal.index >= 0) {
    material.normalTexture = textures.get(normal.index, TextureKind::Normal, where + " normalTexture");
    if (!std::isfinite(narrowToFloat(normal.scale)))
      failFile(fileName, fmt::format("{}: normalTexture.scale is not finite", where));
    material.normalScale = narrowToFloat(normal.scale);
    if (normal.texCoord != 0)
      warnings.add(fmt::format("{}: normalTexture uses TEXCOORD_{}; TEXCOORD_0 is used", where, normal.texCoord));
  }

  // Metallic-roughness (glTF 2.0 section 3.9.2): factors in [0, 1], roughness in the texture's
  // green channel and metallic in its blue, both linear.
  auto unitFactor = [&](double value, const char* name) {
    if (!std::isfinite(value) || value < 0.0 || value > 1.0)
      failFile(fileName, fmt::format("{}: {} {} is not in [0, 1]", where, name, value));
    return float(value);
  };
  material.metallicFactor = unitFactor(source.pbrMetallicRoughness.metallicFactor, "metallicFactor");
  material.roughnessFactor = unitFactor(source.pbrMetallicRoughness.roughnessFactor, "roughnessFactor");
  auto texCoordWarning = [&](int texCoord, const char* name) {
    if (texCoord != 0) warnings.add(fmt::format("{}: {} uses TEXCOORD_{}; TEXCOORD_0 is used", where, name, texCoord));
  };
  const tinygltf::TextureInfo& metallicRoughness = source.pbrMetallicRoughness.metallicRoughnessTexture;
  if (metallicRoughness.index >= 0) {
    material.metallicRoughnessTexture =
        textures.get(metallicRoughness.index, TextureKind::Linear, where + " metallicRoughnessTexture");
    texCoordWarning(metallicRoughness.texCoord, "metallicRoughnessTexture");
  }
  const tinygltf::OcclusionTextureInfo& occlusion = source.occlusionTexture;
  if (occlusion.index >= 0) {
    material.occlusionTexture = textures.get(occlusion.index, TextureKind::Linear, where + " occlusionTexture");
    material.occlusionStrength = unitFactor(occlusion.strength, "occlusionTexture.strength");
    texCoordWarning(occlusion.texCoord, "occlusionTexture");
  }
  const auto& emissive = source.emissiveFactor;
  if (emissive.size() != 3 || !allFinite(emissive) ||
      !std::all_of(emissive.begin(), emissive.end(), [](double e) { return e >= 0.0 && e <= 1.0; }))
    failFile(fileName, fmt::format("{}: emissiveFactor must be 3 numbers in [0, 1]", where));
  double emissiveStrength = 1.0;
  if (auto it = source.extensions.find("KHR_materials_emissive_strength"); it != source.extensions.end()) {
    const tinygltf::Value& strength = it->second.Get("emissiveStrength");
    if (strength.Type() != tinygltf::NULL_TYPE) {
      emissiveStrength = strength.IsNumber() ? strength.GetNumberAsDouble() : -1.0;
      if (!(emissiveStrength >= 0.0) || !std::isfinite(narrowToFloat(emissiveStrength)))
        failFile(fileName, fmt::format("{}: KHR_materials_emissive_strength.emissiveStrength must be a finite "
                                       "number >= 0", where));
    }
  }
  material.emissiveFactor = narrowToFloat(glm::dvec3(emissive[0], emissive[1], emissive[2]) * emissiveStrength);
  if (!isFinite(material.emissiveFactor))
    failFile(fileName, fmt::format("{}: emissiveFactor x emissiveStrength overflows single precision", where));
  const tinygltf::TextureInfo& emissiveTexture = source.emissiveTexture;
  if (emissiveTexture.index >= 0) {
    material.emissiveTexture = textures.get(emissiveTexture.index, TextureKind::Color, where + " emissiveTexture");
    texCoordWarning(emissiveTexture.texCoord, "emissiveTexture");
  }

  if (source.alphaMode == "OPAQUE" || source.alphaMode.empty()) material.alphaMode = AlphaMode::Opaque;
  else if (source.alphaMode == "MASK") material.alphaMode = AlphaMode::Mask;
  else if (source.alphaMode == "BLEND") material.alphaMode = AlphaMode::Blend;
  else failFile(fileName, fmt::format("{}: alphaMode {} is not OPAQUE, MASK or BLEND", where, quoteForMessage(source.alphaMode)));
  if (!std::isfinite(source.alphaCutoff) || source.alphaCutoff < 0.0)
    failFile(fileName, fmt::format("{}: alphaCutoff {} must be a finite number >= 0", where, source.alphaCutoff));
  material.alphaCutoff = float(std::min(source.alphaCutoff, 2.0));  // above 1 every texel is cut out
  material.doubleSided = source.doubleSided;
  return material;
}

// ---- 5c. camera and lights -----------------------------------------------------------------------

std::optional<Camera> firstPerspectiveCamera(const tinygltf::Model& model, const std::vector<NodeInstance>& nodes,
                                             const Aabb& bounds, const std::string& fileName,
                                             Warnings& warnings) {
  for (const NodeInstance& instance : nodes) {
    int index = model.nodes[size_t(instance.node)].camera;
    if (index < 0) continue;
    if (size_t(index) >= model.cameras.size())
      failFile(fileName, fmt::format("node {}: camera {} does not exist ({} cameras)", instance.node,
                                     index, model.cameras.size()));
    const tinygltf::Camera& source = model.cameras[size_t(index)];
    if (source.type != "perspective") {
      warnings.add(fmt::format("node {}: camera {} is {}, not perspective; skipped", instance.node,
                               index, quoteForMessage(source.type)));
      continue;
    }
    const auto& p = source.perspective;
    const std::string where = fmt::format("camera {}", index);
    if (!(p.yfov > 0.0 && p.yfov < glm::pi<double>()))
      failFile(fileName, fmt::format("{}: yfov {} is not in (0, pi)", where, p.yfov));
    if (!(p.znear > 0.0 && std::isfinite(p.znear)))
      failFile(fileName, fmt::format("{}: znear {} must be finite and > 0", where, p.znear));
    if (!(p.zfar == 0.0 || (p.zfar > p.znear && std::isfinite(p.zfar))))
      failFile(fileName, fmt::format("{}: zfar {} must be greater than znear {}", where, p.zfar, p.znear));
    glm::dvec3 position(instance.worldFromNode[3]);
    glm::dvec3 forward = glm::dmat3(instance.worldFromNode) * glm::dvec3(0.0, 0.0, -1.0);  // glTF looks down -Z
    double length = glm::length(forward);
    if (!(length > 1e-12) || !std::isfinite(length)) {
      warnings.add(fmt::format("node {}: camera {} has a degenerate transform; skipped", instance.node, index));
      continue;
    }
    forward /= length;
    Camera camera;
    camera.position = narrowToFloat(position);
    if (!isFinite(camera.position) || !std::isfinite(camera.nearPlane) || !std::isfinite(camera.farPlane)) {
      warnings.add(fmt::format("node {}: camera {} is not finite in single precision; skipped", instance.node, index));
      continue;
    }
    camera.fovYDegrees = narrowToFloat(glm::degrees(p.yfov));
    camera.nearPlane = narrowToFloat(p.znear);
    camera.farPlane = narrowToFloat(p.zfar);  // 0: infinite in glTF, fitted to the scene here
    // The target only fixes the direction; put it where the view ray passes the scene's centre.
    double distance = glm::dot(glm::dvec3(bounds.center()) - position, forward);
    if (!(distance > p.znear)) distance = std::max<double>(glm::length(bounds.extent()), 1.0);
    camera.target = narrowToFloat(position + forward * distance);
    return camera;
  }
  return std::nullopt;
}

// KHR_lights_punctual: point, spot and directional lights in the specification's units (point and
// spot intensity in candela, directional in lux), at and along their nodes' world transforms (a
// light shines down its node's -Z). A point or spot light with a range falls off as glTF's
// recommended window, clamp(1 - (d / range)^4, 0, 1)^2 / d^2 (LightFalloff::InverseSquareWindow);
// without one as the plain inverse square, attenuation (A0, A1, A2) = (0, 0, 1), cut off where it
// falls under the threshold (the range is derived).
LightSet punctualLights(const tinygltf::Model& model, const std::vector<NodeInstance>& nodes,
                        const std::string& fileName) {
  std::vector<PointLight> lights;
  uint32_t directional = 0;
  for (const NodeInstance& instance : nodes) {
    const auto& extensions = model.nodes[size_t(instance.node)].extensions;
    auto it = extensions.find("KHR_lights_punctual");
    if (it == extensions.end() || !it->second.IsObject()) continue;
    const tinygltf::Value& value = it->second.Get("light");
    // tinygltf keeps integers as int; a real must be converted here, range-checked first.
    double number = value.IsNumber() ? value.GetNumberAsDouble() : -1.0;
    if (!(number >= 0.0 && number < double(model.lights.size())) || number != std::floor(number))
      failFile(fileName, fmt::format("node {}: KHR_lights_punctual light index is not one of the {} "
                                     "lights", instance.node, model.lights.size()));
    auto index = int(number);
    const tinygltf::Light& source = model.lights[size_t(index)];
    const std::string where = fmt::format("node {} (KHR_lights_punctual light {})", instance.node, index);
    PointLight light;
    if (source.type == "point") light.type = LightType::Point;
    else if (source.type == "spot") light.type = LightType::Spot;
    else if (source.type == "directional") light.type = LightType::Directional;
    else failFile(fileName, fmt::format("light {}: unknown type {}", index, quoteForMessage(source.type)));
    if (lights.size() >= kMaxLights) failFile(fileName, fmt::format("more than {} lights", kMaxLights));
    if (light.type == LightType::Directional && ++directional > kMaxDirectionalLights)
      failFile(fileName, fmt::format("{}: more than {} directional lights (each lights every pixel; at most {} "
                                     "are supported)",
                                     where, kMaxDirectionalLights, kMaxDirectionalLights));
    light.position = narrowToFloat(glm::dvec3(instance.worldFromNode[3]));
    if (light.type != LightType::Point) {
      const glm::dvec3 forward = glm::dmat3(instance.worldFromNode) * glm::dvec3(0.0, 0.0, -1.0);
      const double length = glm::length(forward);
      if (!(length > 1e-12) || !std::isfinite(length))
        failFile(fileName, fmt::format("{}: the node's transform gives the {} light no direction", where,
                                       source.type));
      light.direction = narrowToFloat(forward / length);
    }
    if (!source.color.empty()) {
      if (source.color.size() != 3 || !allFinite(source.color))
        failFile(fileName, fmt::format("light {}: color must be 3 finite numbers", index));
      light.color = narrowToFloat(glm::dvec3(source.color[0], source.color[1], source.color[2]));
    }
    light.intensity = narrowToFloat(source.intensity);
    light.attenuation = glm::vec3(0.0f, 0.0f, 1.0f);
    if (light.type != LightType::Directional) {  // glTF: range is "supported only for point and spot lights"
      if (source.range < 0.0 || !std::isfinite(source.range))
        failFile(fileName, fmt::format("{}: range {} must be > 0 (or absent: infinite)", where, source.range));
      light.range = narrowToFloat(source.range);  // tinygltf: 0 when absent (infinite) -> derived
      if (light.range > 0.0f) light.falloff = LightFalloff::InverseSquareWindow;
    }
    if (light.type == LightType::Spot) {
      light.innerConeAngle = narrowToFloat(source.spot.innerConeAngle);
      light.outerConeAngle = narrowToFloat(source.spot.outerConeAngle);
    }
    try {
      validateLight(light, lights.size());
    } catch (const Error& e) {
      failFile(fileName, fmt::format("{}: {}", where, e.what()));
    }
    lights.push_back(light);
  }
  return LightSet(std::move(lights));
}

std::string sceneNameOf(const std::string& fileName) {
  std::string stem = fs::path(fileName).stem().string();
  return stem.empty() ? fileName : stem;
}

// Coordinates a float camera survives: the automatic camera and the renderer square distances
// (1e18^2 = 1e36 < FLT_MAX = 3.4e38), and procedural lights are placed inside the bounds.
constexpr float kMaxSceneCoordinate = 1e18f;

void checkSceneExtent(const Aabb& bounds, const std::string& what, const std::string& fileName) {
  for (int c = 0; c < 3; ++c)
    if (!(std::fabs(bounds.min[c]) <= kMaxSceneCoordinate && std::fabs(bounds.max[c]) <= kMaxSceneCoordinate))
      failFile(fileName, fmt::format("{} ({:g}, {:g}, {:g}) .. ({:g}, {:g}, {:g}) reach beyond +-{:g}, more than a "
                                     "float camera and its lighting survive; scale the scene down",
                                     what, bounds.min.x, bounds.min.y, bounds.min.z, bounds.max.x, bounds.max.y,
                                     bounds.max.z, kMaxSceneCoordinate));
}

Scene buildScene(const tinygltf::Model& model, const std::string& fileName, const GltfLoadOptions& options,
                 Warnings& warnings) {
  checkAssetAndExtensions(model, fileName);
  std::vector<int> parent = checkNodeForest(model, fileName);
  std::vector<int> roots = sceneRoots(model, parent, fileName, warnings);
  std::vector<NodeInstance> nodes = walkNodes(model, roots, fileName);
  for (const NodeInstance& instance : nodes) {
    const tinygltf::Node& node = model.nodes[size_t(instance.node)];
    if (node.mesh < -1 || node.mesh >= int(model.meshes.size()))
      failFile(fileName, fmt::format("node {}: mesh {} does not exist ({} meshes)", instance.node,
                                     node.mesh, model.meshes.size()));
  }
  if (!model.skins.empty()) warnings.add("skins are ignored: skinned meshes load in their bind pose");
  if (!model.animations.empty()) warnings.add("animations are ignored");

  AccessorReader reader(model, fileName);
  std::vector<MeshPlan> plans = planMeshes(model, reader, fileName, warnings);
  checkGeometryBudget(model, nodes, plans, options, fileName);

  Scene scene;
  scene.name = sceneNameOf(fileName);
  scene.physicalMaterials = true;
  scene.textures.push_back(solidTexture(255, 255, 255, 255, /*srgb=*/true));    // 0: white
  scene.textures.push_back(solidTexture(128, 128, 255, 255, /*srgb=*/false));   // 1: flat normal

  MaterialSlots slots;
  std::map<std::pair<size_t, size_t>, PrimitiveData> primitiveCache;
  for (const NodeInstance& instance : nodes) {
    int mesh = model.nodes[size_t(instance.node)].mesh;
    if (mesh < 0 || plans[size_t(mesh)].outputVertices == 0) continue;
    const double det = glm::determinant(glm::dmat3(instance.worldFromNode));
    if (!(std::fabs(det) > 1e-30) || !std::isfinite(det)) {
      warnings.add(fmt::format("node {}: singular transform (determinant {}); its mesh is skipped",
                               instance.node, det));
      continue;
    }
    const auto& primitivePlans = plans[size_t(mesh)].primitives;
    for (size_t p = 0; p < primitivePlans.size(); ++p) {
      const PrimitivePlan& plan = primitivePlans[p];
      if (!plan.drawable) continue;
      std::string where = fmt::format("mesh {} primitive {}", mesh, p);
      auto key = std::make_pair(size_t(mesh), p);
      auto cached = primitiveCache.find(key);
      if (cached == primitiveCache.end())
        cached = primitiveCache.emplace(key, readPrimitive(plan, reader, where, fileName)).first;
      uint32_t slot = slots.slot(plan.material);
      appendInstance(cached->second, instance.worldFromNode, fmt::format("node {} {}", instance.node, where),
                     options, fileName, scene, slots.triangles[slot]);
    }
  }
  primitiveCache.clear();
  if (scene.vertices.empty()) failFile(fileName, "nothing to draw: the scene has no triangles");

  TextureCache textures(model, options, fileName, scene);
  for (size_t slot = 0; slot < slots.gltfIndexOf.size(); ++slot) {
    scene.materials.push_back(convertMaterial(model, slots.gltfIndexOf[slot], textures, fileName, warnings));
    appendChunks(scene.vertices, slots.triangles[slot], uint32_t(slot), options.maxTrianglesPerChunk,
                 scene.indices, scene.draws);
    slots.triangles[slot] = {};
  }
  for (const DrawChunk& draw : scene.draws) scene.bounds.extend(draw.bounds);
  checkSceneExtent(scene.bounds, "the scene's bounds", fileName);
  scene.camera = firstPerspectiveCamera(model, nodes, scene.bounds, fileName, warnings);
  scene.lights = punctualLights(model, nodes, fileName);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (scene.lights[i].type == LightType::Directional) continue;  // no position: it shines from infinity
    const glm::vec3 p = scene.lights[i].position;
    checkSceneExtent(Aabb{p, p}, fmt::format("{} light {}", lightTypeName(scene.lights[i].type), i), fileName);
  }
  return scene;
}

}  // namespace

Scene loadGltfSceneFromMemory(std::span<const uint8_t> bytes, const std::string& name, GltfFormat format,
                              const std::string& baseDir, const GltfLoadOptions& options) {
  Warnings warnings(options.warnings, name);
  // tinygltf takes 32-bit lengths.
  if (bytes.size() > std::min<uint64_t>(options.maxFileBytes, 0xFFFFFFFFull))
    failFile(name, fmt::format("the file is {} bytes, more than the limit of {}", bytes.size(),
                               std::min<uint64_t>(options.maxFileBytes, 0xFFFFFFFFull)));
  bool binary = format == GltfFormat::Binary ||
                (format == GltfFormat::Detect && bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF"));
  std::span<const uint8_t> json = bytes;
  if (binary) {
    json = splitGlb(bytes, name).json;
    // The spec pads the JSON chunk with spaces; tolerate writers that pad with NULs.
    for (int pad = 0; pad < 3 && !json.empty() && json.back() == 0; ++pad) json = json.first(json.size() - 1);
  }
  checkJsonText(json, name);
  checkGltfJsonBudget(json, name);
  prevalidateGltfJson(json, name, !baseDir.empty());
  tinygltf::Model model = parseWithTinygltf(bytes, binary, name, baseDir, options, warnings);
  return buildScene(model, name, options, warnings);
}

Scene loadGltfScene(const std::string& path, const GltfLoadOptions& options) {
  std::vector<uint8_t> bytes = readWholeFile(path, std::min<uint64_t>(options.maxFileBytes, 0xFFFFFFFFull));
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  GltfFormat format = extension == ".glb" ? GltfFormat::Binary
                      : extension == ".gltf" ? GltfFormat::Text
                                             : GltfFormat::Detect;
  std::string folder = fs::absolute(fs::path(path)).parent_path().string();
  return loadGltfSceneFromMemory(bytes, path, format, folder, options);
}

}  // namespace unilight
