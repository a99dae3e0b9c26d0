// The README's Library example, compiled and run as written against the installed package.
#include <unilight/unilight.h>

int main() {
  unilight::Engine engine({.device = "", .validation = false});  // headless; no globals
  unilight::Scene scene = unilight::makeCourtyardScene();         // or unilight::loadGltfScene("room.glb")
  unilight::LightSet lights = unilight::LightSet::procedural(
      {.count = 1000, .seed = 1, .radius = 2.0f}, scene.bounds.min, scene.bounds.max);
  auto renderer = engine.createRenderer(scene, {.technique = unilight::Technique::Auto,  // tiled on a CPU (maxLights 0)
                                                .width = 640, .height = 360});
  for (int frame = 0; frame < 4; ++frame) {
    unilight::FrameStats stats = renderer->renderFrame(*scene.camera, lights, frame / 60.0);  // lights move
    // stats.frameMs, stats.passes (upload, cull, raster, lighting, resolve), stats.clock
  }
  unilight::writePng(renderer->readback(), "frame.png");
}
