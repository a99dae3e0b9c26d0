#include "camera_controller.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/glm.hpp>

namespace unilight::view {
namespace {

constexpr double kOrbitRadiansPerPixel = 0.005;
constexpr float kMaxPitch = 1.55f;  // just short of straight up or down, where yaw is undefined
constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};

int flyKeyIndex(int key) {
  switch (key) {
    case GLFW_KEY_W: return 0;
    case GLFW_KEY_A: return 1;
    case GLFW_KEY_S: return 2;
    case GLFW_KEY_D: return 3;
    case GLFW_KEY_Q: return 4;
    case GLFW_KEY_E: return 5;
    default: return -1;
  }
}

}  // namespace

void CameraController::reset(const Camera& camera, const Aabb& sceneBounds) {
  camera_ = camera;
  sceneSize_ = sceneBounds.valid() ? std::max(glm::length(sceneBounds.extent()), 1e-3f) : 10.0f;
}

void CameraController::frameScene(const Aabb& sceneBounds) {
  float fov = camera_.fovYDegrees;
  camera_ = frameBounds(sceneBounds);
  camera_.fovYDegrees = fov;
}

void CameraController::handle(const InputEvent& e, bool uiOwnsMouse, bool uiOwnsKeyboard) {
  switch (e.kind) {
    case InputEvent::Kind::Key: {
      if (e.code == GLFW_KEY_LEFT_SHIFT || e.code == GLFW_KEY_RIGHT_SHIFT) fast_ = e.pressed;
      int i = flyKeyIndex(e.code);
      // A release always counts, so that a key pressed before the UI took focus never sticks.
      if (i >= 0 && (!e.pressed || !uiOwnsKeyboard)) keys_[i] = e.pressed;
      break;
    }
    case InputEvent::Kind::MouseButton:
      if (!e.pressed) {
        if (e.code == GLFW_MOUSE_BUTTON_LEFT) orbiting_ = false;
        if (e.code == GLFW_MOUSE_BUTTON_RIGHT || e.code == GLFW_MOUSE_BUTTON_MIDDLE) panning_ = false;
      } else if (!uiOwnsMouse) {
        if (e.code == GLFW_MOUSE_BUTTON_LEFT) orbiting_ = true;
        if (e.code == GLFW_MOUSE_BUTTON_RIGHT || e.code == GLFW_MOUSE_BUTTON_MIDDLE) panning_ = true;
      }
      break;
    case InputEvent::Kind::MouseMove:
      if (haveCursor_) {
        double dx = e.x - cursorX_, dy = e.y - cursorY_;
        if (orbiting_) orbit(dx, dy);
        else if (panning_) pan(dx, dy);
      }
      cursorX_ = e.x;
      cursorY_ = e.y;
      haveCursor_ = true;
      break;
    case InputEvent::Kind::Scroll:
      if (!uiOwnsMouse) zoom(e.y);
      break;
  }
}

void CameraController::releaseAll() {
  std::fill(std::begin(keys_), std::end(keys_), false);
  fast_ = orbiting_ = panning_ = false;
}

void CameraController::orbit(double dx, double dy) {
  glm::vec3 offset = camera_.position - camera_.target;
  float r = glm::length(offset);
  if (!(r > 0.0f)) return;
  float yaw = std::atan2(offset.x, offset.z) - float(dx * kOrbitRadiansPerPixel);
  float pitch = std::asin(std::clamp(offset.y / r, -1.0f, 1.0f)) + float(dy * kOrbitRadiansPerPixel);
  pitch = std::clamp(pitch, -kMaxPitch, kMaxPitch);
  camera_.position =
      camera_.target + r * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

void CameraController::pan(double dx, double dy) {
  glm::vec3 forward = camera_.target - camera_.position;
  float r = glm::length(forward);
  if (!(r > 0.0f)) return;
  forward /= r;
  glm::vec3 right = glm::normalize(glm::cross(forward, kUp));
  glm::vec3 up = glm::cross(right, forward);
  // One pixel moves the target by about one pixel's worth of the view at the target's distance.
  float metresPerPixel = r * 0.0015f;
  glm::vec3 move = (-float(dx) * right + float(dy) * up) * metresPerPixel;
  camera_.position += move;
  camera_.target += move;
}

void CameraController::zoom(double steps) {
  glm::vec3 offset = camera_.position - camera_.target;
  float r = glm::length(offset);
  float newR = std::max(r * float(std::pow(0.88, steps)), sceneSize_ * 1e-3f);
  if (r > 0.0f) camera_.position = camera_.target + offset * (newR / r);
}

void CameraController::update(double dt) {
  glm::vec3 forward = camera_.target - camera_.position;
  if (!(glm::length(forward) > 0.0f)) return;
  forward = glm::normalize(forward);
  glm::vec3 right = glm::normalize(glm::cross(forward, kUp));
  glm::vec3 move = forward * float(keys_[0] - keys_[2]) + right * float(keys_[3] - keys_[1]) +
                   kUp * float(keys_[5] - keys_[4]);
  if (move == glm::vec3(0.0f)) return;
  // A quarter of the scene a second, four times that with Shift.
  float speed = sceneSize_ * 0.25f * (fast_ ? 4.0f : 1.0f);
  move = glm::normalize(move) * speed * float(dt);
  camera_.position += move;
  camera_.target += move;
}

std::string CameraController::cameraArgument() const {
  const Camera& c = camera_;
  return fmt::format("--camera={},{},{}:{},{},{}:{}", c.position.x, c.position.y, c.position.z, c.target.x, c.target.y,
                     c.target.z, c.fovYDegrees);
}

}  // namespace unilight::view
