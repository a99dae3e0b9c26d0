// Orbit, fly and zoom over a unilight::Camera. Left drag orbits the target, right drag pans,
// the wheel zooms towards the target, W/A/S/D fly (Q/E down and up, Shift faster).
#pragma once

#include <string>

#include <unilight/scene.h>

#include "window.h"

namespace unilight::view {

class CameraController {
 public:
  // A new view; speeds scale with the scene's size.
  void reset(const Camera& camera, const Aabb& sceneBounds);
  // F: the default view of the scene (frameBounds), keeping the field of view.
  void frameScene(const Aabb& sceneBounds);

  // uiOwnsMouse/uiOwnsKeyboard: the UI is using the input (a slider is dragged, a field edited).
  void handle(const InputEvent& event, bool uiOwnsMouse, bool uiOwnsKeyboard);
  // Flies with the keys held, dtSeconds after the last update.
  void update(double dtSeconds);
  // Forgets held keys and buttons (focus lost, window minimized).
  void releaseAll();

  const Camera& camera() const { return camera_; }
  void setFov(float degrees) { camera_.fovYDegrees = degrees; }
  // The --camera argument that renders this view headless: x,y,z:tx,ty,tz:fov (shortest exact floats).
  std::string cameraArgument() const;

 private:
  void orbit(double dx, double dy);
  void pan(double dx, double dy);
  void zoom(double steps);

  Camera camera_;
  float sceneSize_ = 10.0f;
  bool keys_[6] = {};  // W, A, S, D, Q, E held
  bool fast_ = false;
  bool orbiting_ = false, panning_ = false;
  bool haveCursor_ = false;
  double cursorX_ = 0, cursorY_ = 0;
};

}  // namespace unilight::view
