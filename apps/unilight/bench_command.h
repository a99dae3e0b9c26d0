#pragma once

#include <CLI/CLI.hpp>

#include "cli_common.h"

namespace unilight::cli {

// `unilight bench`, parsed and checked (see cli_common.h).
struct BenchOptions {
  SceneOptions scene;
  std::vector<Technique> techniques{allTechniques().begin(), allTechniques().end()};
  std::vector<uint64_t> lightCounts = {1, 10, 100, 1000, 10000, 100000, 1000000};
  std::vector<std::pair<uint32_t, uint32_t>> sizes = {{1920, 1080}};
  std::vector<std::string> modes = {"fixed", "coverage"};
  uint64_t frames = 50;
  uint64_t warmup = 5;
  std::string outDir = "out/bench";
  uint64_t referenceLights = 100000;
  float coverage = 64.0f;
  uint64_t maxBruteForce = 10000;
  bool quick = false;
  // Every technique in this process; by default bench runs itself once per technique (a fresh
  // process each, as long runs slowed on a shared card) and merges their results.
  bool singleProcess = false;
  // The command line bench was started with (main's argv), to run itself per technique.
  std::vector<std::string> commandLine;
};

void addBenchCommand(CLI::App& app, BenchOptions& options);
int runBench(BenchOptions options);

}  // namespace unilight::cli
