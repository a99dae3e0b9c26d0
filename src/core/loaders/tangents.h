// Tangent frames for vertices whose file has no TANGENT.
//
// The algorithm: for each triangle, the directions of increasing u (dP/du) and v (dP/dv) from its
// UV derivatives, normalized and added to each of its corners weighted by the corner's angle; per
// vertex, Gram-Schmidt of the summed dP/du against the normal gives T, and the handedness w is
// chosen so that B = w * cross(N, T) points along -dP/dv: glTF's texture origin is the top-left
// corner, so a normal map's +Y (green, "up" in the image) is the direction of decreasing v.
//
// How this differs from MikkTSpace (which glTF asks for): MikkTSpace also weights by angle, but
// it projects each face's tangent onto the vertex normal before averaging, splits a vertex whose
// triangles disagree in handedness (mirrored UVs) or in frame into separate tangent spaces, and
// treats degenerate triangles specially. We average across everything sharing a vertex index
// and fall back to an arbitrary perpendicular where the sum vanishes. On ordinary UV layouts both
// agree to a few degrees; at mirrored seams ours is smoothed where MikkTSpace's is split. The
// avocado test in tests/loaders measures the difference against the file's own tangents.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace unilight::loaders {

// Writes a unit tangent with handedness (w = +1 or -1) for every vertex. `triangles` holds 3
// vertex indices per triangle (all < positions.size()); normals are unit; uvs may be empty
// (then every tangent is an arbitrary unit perpendicular to its normal, w = +1).
void computeTangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                     std::span<const glm::vec2> uvs, std::span<const uint32_t> triangles,
                     std::span<glm::vec4> tangents);

// Replaces every normal that is not a unit-normalizable vector (zero length) by the
// area-weighted normal of the triangles around the vertex, or +Z if those are degenerate too.
void repairNormals(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles,
                   std::span<glm::vec3> normals);

// A unit vector perpendicular to the unit vector n.
glm::vec3 anyPerpendicular(glm::vec3 n);

}  // namespace unilight::loaders
