#pragma once

#include <CLI/CLI.hpp>

#include "cli_common.h"

namespace unilight::cli {

struct BenchOptions {
  SceneOptions scene;
  std::string techniques = "all";
  std::string lightCounts = "1,10,100,1000,10000,100000,1000000";
  std::string sizes = "1920x1080";
  std::string modes = "fixed,coverage";
  std::string framesText = "50";
  std::string warmupText = "5";
  std::string outDir = "out/bench";
  std::string referenceLightsText = "100000";
  std::string referenceCoverageText = "64";
  std::string maxBruteForceText = "10000";
  bool quick = false;
};

void addBenchCommand(CLI::App& app, BenchOptions& options);
int runBench(BenchOptions options);

}  // namespace unilight::cli
