// unilight bench: one process per technique by default (merged into one bench.json), the exact
// ideal's columns, and --single-process. Tiny sweeps (32x18, a few lights) on lavapipe.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace unilight::test {
namespace {

std::vector<std::string> benchArgs(const fs::path& out) {
  return {"bench", "--validation", "--techniques", "deferred,unified", "--light-counts", "300,3000", "--sizes", "32x18",
          "--modes", "fixed", "--frames", "1", "--warmup", "0", "--out-dir", out.string()};
}

TEST(Bench, RunsOneProcessPerTechniqueAndReportsTheExactIdeal) {
  ScratchDir dir;
  const CliResult r = runCli(benchArgs(dir.path()));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("deferred in a process of its own"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unified in a process of its own"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "per-technique/deferred/bench.json"));
  EXPECT_TRUE(fs::exists(dir / "per-technique/unified/bench.json"));
  const nlohmann::json j = nlohmann::json::parse(readFile(dir / "bench.json"));
  ASSERT_EQ(j.at("points").size(), 4u);
  std::map<uint64_t, double> exactPairs;  // per light count: the same for both techniques
  for (const auto& p : j.at("points")) {
    SCOPED_TRACE(p.dump());
    ASSERT_EQ(p.at("status"), "ok");
    ASSERT_EQ(p.at("exactStatus"), "ok");
    const double exact = p.at("exactPairs"), walked = p.at("listPairs");
    EXPECT_GT(exact, 0.0);
    EXPECT_LE(exact, walked) << "every light in range is walked: efficiency <= 1";
    EXPECT_DOUBLE_EQ(p.at("listEfficiency").get<double>(), exact / walked);
    EXPECT_GT(p.at("lightingVsExactIdeal").get<double>(), 0.0);
    auto [it, first] = exactPairs.emplace(p.at("lights").get<uint64_t>(), exact);
    if (!first) EXPECT_EQ(it->second, exact) << "the exact count does not depend on the technique";
  }
  const std::string csv = readFile(dir / "bench.csv");
  EXPECT_NE(csv.find("exact_ideal_lighting_ms,list_efficiency"), std::string::npos);
  EXPECT_NE(r.out.find("exact/px"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("per-technique"), std::string::npos) << r.out;
}

TEST(Bench, SingleProcessKeepsEveryTechniqueInOne) {
  ScratchDir dir;
  std::vector<std::string> args = benchArgs(dir.path());
  args.push_back("--single-process");
  const CliResult r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_FALSE(fs::exists(dir / "per-technique"));
  EXPECT_EQ(r.err.find("in a process of its own"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir / "bench.json"));
  EXPECT_EQ(j.at("points").size(), 4u);
}

// 'fixed' keeps a given --radius (a user's light size); without it, the coverage's radius.
TEST(Bench, FixedModeKeepsAGivenRadius) {
  ScratchDir dir;
  std::vector<std::string> args = benchArgs(dir.path());
  for (const char* a : {"--single-process", "--radius", "4"}) args.push_back(a);
  const CliResult r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir / "bench.json"));
  ASSERT_EQ(j.at("points").size(), 4u);
  for (const auto& p : j.at("points")) EXPECT_FLOAT_EQ(p.at("radius").get<float>(), 4.0f) << p.dump();
}

}  // namespace
}  // namespace unilight::test
