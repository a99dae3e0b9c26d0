// unilight: the command-line client of the unilight library (render, bench, devices).
#include <iostream>

#include <fmt/format.h>

#include "cli_common.h"
#include "bench_command.h"
#include "render_command.h"
#include "view/view_command.h"

using namespace unilight;

int main(int argc, char** argv) {
  CLI::App app{"unilight: per-pixel lighting of a scene by any number of dynamic point lights, on Vulkan"};
  app.set_version_flag("--version", std::string("unilight ") + versionString());
  app.require_subcommand(1);
  cli::RenderOptions render;
  cli::addRenderCommand(app, render);
  cli::BenchOptions bench;
  cli::addBenchCommand(app, bench);
  cli::ViewOptions view;
  cli::addViewCommand(app, view);
  CLI::App* devices = app.add_subcommand("devices", "list the Vulkan devices");
  CLI::App* compare = app.add_subcommand("compare", "compare two PNGs channel by channel");
  std::string compareA, compareB, compareDiff;
  int compareTolerance = 2;
  compare->add_option("a", compareA, "first PNG")->required();
  compare->add_option("b", compareB, "second PNG")->required();
  compare->add_option("--tolerance", compareTolerance, "largest allowed difference per channel (of 255)")
      ->default_str("2");
  compare->add_option("--diff", compareDiff, "write |a - b| x 16 as a PNG");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : cli::kExitBadInput;
  }
  try {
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
    if (compare->parsed()) return cli::runCompare(compareA, compareB, compareTolerance, compareDiff);
  } catch (const Error& e) {
    std::cerr << "unilight: error: " << e.what() << "\n";
    return cli::exitCodeFor(e);
  } catch (const std::exception& e) {
    std::cerr << "unilight: error: " << e.what() << "\n";
    return cli::kExitFailure;
  }
  return 0;
}
