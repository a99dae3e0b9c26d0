// Determinism of the whole pipeline, through the CLI: the same arguments (animated lights, several
// frames, every technique) give byte-identical PNGs, and another seed gives different ones.
#include "cli_test_util.h"
#include "unilight/unilight.h"

namespace unilight::test {
namespace {

// Renders with `seed` into a fresh directory and returns {file name -> bytes} of what it wrote.
std::vector<std::pair<std::string, std::string>> renderAll(const ScratchDir& dir, const std::string& seed) {
  const CliResult r = runCli({"render", "--validation", "--technique", "all", "--size", "64x48", "--frames", "3",
                              "--lights", "24", "--seed", seed, "--out", (dir / "sheet.png").string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::pair<std::string, std::string>> files;
  for (const std::string& name : listDirectory(dir.path())) files.emplace_back(name, readFile(dir / name));
  return files;
}

TEST(Determinism, SameArgumentsGiveIdenticalPngs) {
  ScratchDir a, b;
  const auto first = renderAll(a, "11");
  const auto second = renderAll(b, "11");
  // The sheet plus one PNG per technique.
  ASSERT_EQ(first.size(), allTechniques().size() + 1) << "files: " << first.size();
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].first, second[i].first);
    EXPECT_FALSE(first[i].second.empty()) << first[i].first;
    EXPECT_TRUE(first[i].second == second[i].second) << first[i].first << " differs between two identical runs";
  }
}

TEST(Determinism, DifferentSeedGivesDifferentPngs) {
  ScratchDir a, b;
  const auto first = renderAll(a, "11");
  const auto second = renderAll(b, "12");
  ASSERT_EQ(first.size(), allTechniques().size() + 1);
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].first, second[i].first);
    EXPECT_TRUE(first[i].second != second[i].second) << first[i].first << " is the same for seeds 11 and 12";
  }
}

}  // namespace
}  // namespace unilight::test
