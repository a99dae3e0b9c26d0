// A pinhole camera written from unilight's documented conventions alone, for tests that must not
// share the renderer's matrices (gpu_test_util.h's cameraMatrices is a copy of them, so a mirrored
// or flipped image would be copied too). The conventions (include/unilight/scene.h, README):
//   - Camera{position, target, fovYDegrees}: the view looks from position to target, world +y up;
//     fovYDegrees is the full vertical field of view; the aspect ratio is width / height.
//   - x to the right of the view is +x of the image; world up is the top of the image: row 0 is
//     the top row (Vulkan's clip space has y pointing down, and the image is read top to bottom).
//   - pixel (i, j) covers [i, i + 1) x [j, j + 1); its centre (i + 0.5, j + 0.5) is where it is
//     sampled. (Depth conventions, reverse-Z included, do not change which pixel sees what.)
// No matrix library call: the basis and the projection are spelled out with dot products.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "unilight/scene.h"

namespace unilight::test {

class IndependentCamera {
 public:
  IndependentCamera(const Camera& c, uint32_t width, uint32_t height)
      : eye_(c.position), width_(width), height_(height) {
    forward_ = normalized(glm::dvec3(c.target) - eye_);
    // Only views that are not straight up or down: world +y is the up the image shows.
    right_ = normalized(cross(forward_, glm::dvec3(0.0, 1.0, 0.0)));
    up_ = cross(right_, forward_);
    tanHalfY_ = std::tan(double(c.fovYDegrees) * 3.14159265358979323846 / 360.0);
    tanHalfX_ = tanHalfY_ * double(width) / double(height);
  }

  glm::dvec3 eye() const { return eye_; }
  glm::dvec3 right() const { return right_; }
  glm::dvec3 up() const { return up_; }

  // The (unnormalized) direction of the ray through framebuffer position (px, py).
  glm::dvec3 rayThrough(double px, double py) const {
    const double sx = (2.0 * px / width_ - 1.0) * tanHalfX_;  // left edge -1, right edge +1
    const double sy = (1.0 - 2.0 * py / height_) * tanHalfY_;  // top edge +1, bottom edge -1
    return forward_ + right_ * sx + up_ * sy;
  }
  // Where the ray through the centre of pixel (x, y) meets the plane dot(n, p) = offset.
  std::optional<glm::dvec3> pixelOnPlane(uint32_t x, uint32_t y, glm::dvec3 n, double offset) const {
    const glm::dvec3 dir = rayThrough(x + 0.5, y + 0.5);
    const double denom = dot(n, dir);
    if (std::fabs(denom) < 1e-12) return std::nullopt;
    const double s = (offset - dot(n, eye_)) / denom;
    if (s <= 0.0) return std::nullopt;
    return eye_ + dir * s;
  }
  // Continuous framebuffer position of a world point in front of the camera.
  std::optional<glm::dvec2> project(glm::dvec3 world) const {
    const glm::dvec3 v = world - eye_;
    const double depth = dot(v, forward_);
    if (depth <= 0.0) return std::nullopt;
    const double sx = dot(v, right_) / depth / tanHalfX_, sy = dot(v, up_) / depth / tanHalfY_;
    return glm::dvec2((sx + 1.0) * 0.5 * width_, (1.0 - sy) * 0.5 * height_);
  }

 private:
  static double dot(glm::dvec3 a, glm::dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static glm::dvec3 cross(glm::dvec3 a, glm::dvec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  static glm::dvec3 normalized(glm::dvec3 v) { return v / std::sqrt(dot(v, v)); }

  glm::dvec3 eye_, forward_, right_, up_;
  double tanHalfX_ = 0.0, tanHalfY_ = 0.0;
  uint32_t width_ = 0, height_ = 0;
};

}  // namespace unilight::test
