#include "core/loaders/chunking.h"

#include <algorithm>
#include <numeric>

namespace unilight::loaders {

namespace {

struct Range {
  size_t begin, end;  // into the triangle order
};

}  // namespace

void appendChunks(std::span<const Vertex> vertices, std::span<const uint32_t> triangles,
                  uint32_t material, uint32_t maxTriangles, std::vector<uint32_t>& indices,
                  std::vector<DrawChunk>& draws) {
  const size_t triangleCount = triangles.size() / 3;
  if (triangleCount == 0) return;
  maxTriangles = std::max(maxTriangles, 1u);
  std::vector<glm::vec3> centroids(triangleCount);
  for (size_t t = 0; t < triangleCount; ++t)
    // Divided first: the sum of three positions near float's limit would overflow.
    centroids[t] = vertices[triangles[3 * t]].position / 3.0f + vertices[triangles[3 * t + 1]].position / 3.0f +
                   vertices[triangles[3 * t + 2]].position / 3.0f;
  std::vector<uint32_t> order(triangleCount);
  std::iota(order.begin(), order.end(), 0u);

  // Depth-first with an explicit stack, the left half first, so chunks that are neighbours in
  // space are also neighbours in the index buffer.
  std::vector<Range> stack{{0, triangleCount}};
  while (!stack.empty()) {
    Range range = stack.back();
    stack.pop_back();
    if (range.end - range.begin > maxTriangles) {
      Aabb box;
      for (size_t i = range.begin; i < range.end; ++i) box.extend(centroids[order[i]]);
      glm::vec3 extent = box.extent();
      int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      size_t middle = range.begin + (range.end - range.begin) / 2;
      std::nth_element(order.begin() + std::ptrdiff_t(range.begin),
                       order.begin() + std::ptrdiff_t(middle), order.begin() + std::ptrdiff_t(range.end),
                       [&](uint32_t a, uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
      stack.push_back({middle, range.end});
      stack.push_back({range.begin, middle});
      continue;
    }
    DrawChunk chunk;
    chunk.firstIndex = uint32_t(indices.size());
    chunk.indexCount = uint32_t((range.end - range.begin) * 3);
    chunk.material = material;
    for (size_t i = range.begin; i < range.end; ++i) {
      for (int k = 0; k < 3; ++k) {
        uint32_t vertex = triangles[3 * size_t(order[i]) + size_t(k)];
        indices.push_back(vertex);
        chunk.bounds.extend(vertices[vertex].position);
      }
    }
    draws.push_back(chunk);
  }
}

}  // namespace unilight::loaders
