// unilight: the command-line client of the unilight library (render, bench, view, compare, devices).
#include <iostream>

#include <fmt/format.h>

#include "bench_command.h"
#include "cli_common.h"
#include "core/loaders/loader_util.h"
#include "render_command.h"
#include "view/view_command.h"

using namespace unilight;

namespace {
int fail(const std::string& message, int code) {
  std::cerr << "unilight: error: " << loaders::printableText(message) << "\n";
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  // lavapipe frees and reallocates each frame's scene in this process: keep those pages mapped
  // (engine.h). Harmless on a GPU, where the driver allocates little per frame.
  keepFreedHeapMapped();
  CLI::App app{"unilight: per-pixel lighting of a scene by any number of dynamic point lights, on Vulkan"};
  app.set_version_flag("--version", std::string("unilight ") + versionString());
  app.require_subcommand(1);
  cli::RenderOptions render;
  cli::addRenderCommand(app, render);
  cli::BenchOptions bench;
  bench.commandLine.assign(argv, argv + argc);  // bench runs itself once per technique
  cli::addBenchCommand(app, bench);
  cli::ViewOptions view;
  cli::addViewCommand(app, view);
  CLI::App* devices = app.add_subcommand("devices", "list the Vulkan devices");
  cli::CompareOptions compare;
  cli::addCompareCommand(app, compare);
  try {
    // Options are parsed into their types while CLI11 reads them: a bad value throws Error here.
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      int code = app.exit(e);
      return code == 0 ? 0 : cli::kExitBadInput;
    }
    if (devices->parsed()) {
      for (const DeviceInfo& d : Engine::enumerateDevices())
        std::cout << fmt::format("{}: {} ({}, {}, Vulkan {}, {} MiB device-local, timestamps: {})\n", d.index,
                                 d.name, d.type, d.driver, d.apiVersion, d.deviceLocalBytes >> 20,
                                 d.gpuTimestamps ? "GPU" : "wall clock");
      return 0;
    }
    if (app.got_subcommand("render")) return cli::runRender(render);
    if (app.got_subcommand("bench")) return cli::runBench(bench);
    if (app.got_subcommand("view")) return cli::runView(view);
    if (app.got_subcommand("compare")) return cli::runCompare(compare);
  } catch (const cli::RuntimeFailure& e) {
    return fail(e.what(), cli::kExitFailure);
  } catch (const Error& e) {
    return fail(e.what(), cli::exitCodeFor(e));
  } catch (const std::exception& e) {
    return fail(e.what(), cli::kExitFailure);
  }
  return 0;
}
