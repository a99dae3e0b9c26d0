// Splitting a material's triangles into draw chunks: spatially coherent groups of at most
// maxTriangles triangles, each with tight world-space bounds, so that a technique can cull lights
// per chunk.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "unilight/scene.h"

namespace unilight::loaders {

// Appends the chunks of one material's triangles (3 vertex indices each, into `vertices`) to
// `draws`, and their indices to `indices`, chunk after chunk. The split is a recursive median cut
// of the triangle centroids across the longest axis of their bounds, stopping at maxTriangles, so
// chunks come out compact and between half full and full.
void appendChunks(std::span<const Vertex> vertices, std::span<const uint32_t> triangles,
                  uint32_t material, uint32_t maxTriangles, std::vector<uint32_t>& indices,
                  std::vector<DrawChunk>& draws);

}  // namespace unilight::loaders
