// Outputs under hostile conditions (issue 8): the CLI never replaces what is not a regular file,
// never writes over its own input, names the option when a target cannot be used (exit 2),
// reports a failed write as a runtime failure (exit 1) and leaves either every output or none,
// and no temporary, behind.
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <csignal>

#include "cli_test_util.h"

namespace unilight::test {
namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// A small, quick render; the caller appends --out and anything else.
std::vector<std::string> renderArgs() {
  return {"render", "--validation", "--size", "32x24", "--frames", "1", "--lights", "4", "--technique", "unified"};
}

std::vector<std::string> with(std::vector<std::string> args, std::initializer_list<std::string> more) {
  args.insert(args.end(), more);
  return args;
}

bool hasTemporary(const fs::path& dir) {
  for (const std::string& n : listDirectory(dir))
    if (n.rfind(".ul-", 0) == 0 || n.find(".tmp-") != std::string::npos) return true;
  return false;
}

// One triangle with its buffer in a data: URI.
const char* kTriangleGltf = R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAAAAAAIC/"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, -1], "max": [1, 0, 0]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";

// ---- 1. targets that are not regular files --------------------------------------------------------

TEST(HostileOutput, OutThatIsAFifoSymlinkDirectoryOrDeviceIsRefused) {
  ScratchDir dir;
  const fs::path victim = dir / "victim.txt";
  writeFile(victim, "precious");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  fs::create_symlink(victim, dir / "link.png");
  fs::create_directory(dir / "folder.png");
  std::vector<std::string> targets = {"fifo", "link.png", "folder.png"};
  // A device node of our own (the null device's numbers) stands for /dev/null, which an
  // unfixed CLI run as root would replace.
  if (::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) targets.push_back("null");
  for (const std::string& name : targets) {
    SCOPED_TRACE(name);
    const fs::path target = dir / name;
    struct stat before {};
    ASSERT_EQ(::lstat(target.c_str(), &before), 0);
    const CliResult r = runCli(with(renderArgs(), {"--out", target.string()}));
    EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
    struct stat after {};
    ASSERT_EQ(::lstat(target.c_str(), &after), 0) << name << " was removed";
    EXPECT_EQ(after.st_mode & S_IFMT, before.st_mode & S_IFMT) << name << " was replaced";
    EXPECT_EQ(after.st_ino, before.st_ino) << name << " was replaced";
  }
  EXPECT_EQ(readFile(victim), "precious");
  EXPECT_FALSE(hasTemporary(dir.path())) << joined(listDirectory(dir.path()));
}

// ---- 2. an output that is one of the inputs -----------------------------------------------------

TEST(HostileOutput, OutThatIsTheLightsFileOrTheSceneIsRefused) {
  ScratchDir dir;
  const std::string lightsText = R"({"lights": [{"position": [0, 1, 0]}]})";
  const fs::path lights = dir / "lights.json";
  writeFile(lights, lightsText);
  const fs::path scene = dir / "scene.gltf";
  writeFile(scene, kTriangleGltf);
  const fs::path alias = dir / "alias.png";  // another name for the lights file
  fs::create_hard_link(lights, alias);

  for (const fs::path& out : {lights, alias}) {
    SCOPED_TRACE(out.string());
    const CliResult r = runCli(with(renderArgs(), {"--lights-file", lights.string(), "--out", out.string()}));
    EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
    EXPECT_NE(r.err.find("same file as the input"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(lights), lightsText) << "the lights file was overwritten";
  }
  const CliResult r = runCli(with(renderArgs(), {"--scene", scene.string(), "--out", scene.string()}));
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("same file as the input"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(scene), kTriangleGltf) << "the scene was overwritten";
  EXPECT_FALSE(hasTemporary(dir.path())) << joined(listDirectory(dir.path()));
}

TEST(HostileOutput, CompareDiffThatIsAnInputIsRefused) {
  ScratchDir dir;
  const fs::path a = dir / "a.png", b = dir / "b.png";
  ASSERT_EQ(runCli(with(renderArgs(), {"--out", a.string()})).exitCode, 0);
  ASSERT_EQ(runCli(with(renderArgs(), {"--seed", "2", "--out", b.string()})).exitCode, 0);
  const std::string before = readFile(a);
  const CliResult r = runCli({"compare", a.string(), b.string(), "--diff", a.string()});
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--diff"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(a), before) << "compare wrote its diff over its input";
}

// ---- 10. terminal escapes from a file ------------------------------------------------------------

TEST(HostileOutput, NoTerminalControlFromASceneReachesStderr) {
  ScratchDir dir;
  // The buffer's URI sets the terminal title (ESC ] 0 ; ... BEL) and names no file.
  std::string scene = kTriangleGltf;
  const std::string dataUri = "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAAAAAAIC/";
  scene.replace(scene.find(dataUri), dataUri.size(), "\\u001b]0;pwned\\u0007.bin");
  writeFile(dir / "escape.gltf", scene);
  const CliResult r = runCli(with(renderArgs(), {"--scene", (dir / "escape.gltf").string(), "--out",
                                                  (dir / "out.png").string()}));
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "ESC reached stderr";
  EXPECT_EQ(r.err.find('\x07'), std::string::npos) << "BEL reached stderr";
  EXPECT_NE(r.err.find("pwned"), std::string::npos) << r.err;
}

// ---- 9. compare's inputs and values -------------------------------------------------------------

TEST(HostileOutput, CompareRefusesANegativeToleranceAFifoAndABmpNamedPng) {
  ScratchDir dir;
  const fs::path a = dir / "a.png";
  ASSERT_EQ(runCli(with(renderArgs(), {"--out", a.string()})).exitCode, 0);

  CliResult r = runCli({"compare", a.string(), a.string(), "--tolerance", "-1"});
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.out << r.err;
  EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << r.err;

  // A FIFO nobody writes to: opening it for reading would wait forever.
  const fs::path fifo = dir / "fifo.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  r = runCli({"compare", a.string(), fifo.string()});
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;

  // A 1x1 BMP (stb_image would decode it) named .png.
  const unsigned char bmp[] = {'B', 'M', 58, 0, 0, 0, 0, 0, 0, 0, 54, 0, 0, 0, 40, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0,
                               1, 0, 24, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                               255, 0, 0, 0};
  const fs::path fake = dir / "fake.png";
  writeFile(fake, std::string(reinterpret_cast<const char*>(bmp), sizeof(bmp)));
  r = runCli({"compare", fake.string(), fake.string()});
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.out << r.err;
  EXPECT_NE(r.err.find("not a PNG"), std::string::npos) << r.err;
}

// ---- 6. bench --out-dir that cannot be written ---------------------------------------------------

TEST(HostileOutput, BenchOutDirThatCannotBeWrittenFailsNamingTheFile) {
  // /proc/self exists and is a folder, and nobody (root included) can create files in it.
  const CliResult r = runCli({"bench", "--validation", "--techniques", "unified", "--light-counts", "1", "--sizes",
                              "16x16", "--modes", "fixed", "--frames", "1", "--warmup", "0", "--out-dir",
                              "/proc/self"});
  EXPECT_EQ(r.exitCode, kExitFailure) << r.out << r.err;
  EXPECT_NE(r.err.find("/proc/self/bench"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
}

// ---- 7. a folder on the way that is a file -------------------------------------------------------

TEST(HostileOutput, OutInsideARegularFileIsBadInputNamingOut) {
  ScratchDir dir;
  writeFile(dir / "f", "a file");
  const CliResult r = runCli(with(renderArgs(), {"--out", (dir / "f" / "o.png").string()}));
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"f"});
  EXPECT_EQ(readFile(dir / "f"), "a file");
}

// ---- 8. long names and the set of files ----------------------------------------------------------

TEST(HostileOutput, ALegal250CharacterNameIsWritten) {
  ScratchDir dir;
  const std::string name = std::string(246, 'n') + ".png";  // 250 bytes, under NAME_MAX (255)
  const CliResult r = runCli(with(renderArgs(), {"--out", (dir / name).string()}));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{name});
}

TEST(HostileOutput, TechniqueAllRefusesANameThatDoesNotFitBeforeRendering) {
  ScratchDir dir;
  // The sheet's name fits; "<name>-visibility-compute.png" does not.
  const std::string name = std::string(236, 's') + ".png";
  const CliResult r = runCli({"render", "--size", "16x16", "--frames", "1", "--lights", "2", "--technique", "all",
                              "--out", (dir / name).string()});
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("NAME_MAX"), std::string::npos) << r.err;
  EXPECT_TRUE(listDirectory(dir.path()).empty()) << "partial output: " << joined(listDirectory(dir.path()));
}

// ---- a write that fails: exit 1, nothing left ----------------------------------------------------

// A file-size limit stands for a full disk: writes past it fail (EFBIG) as they would with
// ENOSPC. The limit and the ignored SIGXFSZ are inherited by the CLI.
CliResult runCliWithFileSizeLimit(rlim_t bytes, const std::vector<std::string>& args) {
  rlimit old {};
  EXPECT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = bytes;
  EXPECT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  CliResult r = runCli(args);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, oldHandler);
  return r;
}

// --technique all at 16x16: each technique's PNG is about 420 bytes, the sheet about 1.6 KB, so
// under a 1 KB limit only the last file fails: the nine written before it must not stay.
TEST(HostileOutput, TechniqueAllWritesEveryFileOrNone) {
  ScratchDir dir;
  const CliResult r = runCliWithFileSizeLimit(1024, {"render", "--size", "16x16", "--frames", "1", "--lights", "2",
                                                     "--technique", "all", "--out", (dir / "sheet.png").string()});
  EXPECT_EQ(r.exitCode, kExitFailure) << r.err;
  EXPECT_NE(r.err.find("sheet.png"), std::string::npos) << r.err;
  EXPECT_TRUE(listDirectory(dir.path()).empty()) << "partial output: " << joined(listDirectory(dir.path()));
}

TEST(HostileOutput, AFailedWriteIsARuntimeFailureAndLeavesNothing) {
  ScratchDir dir;
  const fs::path out = dir / "frame.png";
  // The 64x48 PNG is larger than 2 KB; the CLI's stdout and stderr are not.
  const CliResult r = runCliWithFileSizeLimit(2048, {"render", "--size", "64x48", "--frames", "1", "--lights", "8",
                                                     "--technique", "unified", "--out", out.string()});
  EXPECT_EQ(r.exitCode, kExitFailure) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_TRUE(listDirectory(dir.path()).empty()) << "left behind: " << joined(listDirectory(dir.path()));
}

// A real full disk: a 4 KiB tmpfs, mounted in a mount namespace of this test process only (the
// CLI it starts inherits it). Needs root; skipped elsewhere.
TEST(HostileOutput, AFullDiskIsARuntimeFailureAndLeavesNothing) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  if (::unshare(CLONE_NEWNS) != 0 || ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    GTEST_SKIP() << "no private mount namespace here";
  ScratchDir dir;
  const fs::path disk = dir / "disk";
  fs::create_directory(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=4k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path out = disk / "frame.png";
  const CliResult r = runCli({"render", "--size", "128x96", "--frames", "1", "--lights", "8", "--technique",
                              "unified", "--out", out.string()});
  const std::vector<std::string> left = listDirectory(disk);
  ::umount(disk.c_str());
  EXPECT_EQ(r.exitCode, kExitFailure) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(left.empty()) << "left behind: " << joined(left);
}

// ---- smaller ones: messages that name the value, exit codes, the lights file --------------------

struct OptionMessage {
  std::vector<std::string> args;
  std::string expected;  // in stderr
};

TEST(HostileOptions, EachBadValueHasItsOwnMessageNamingTheOption) {
  ScratchDir dir;
  const std::vector<OptionMessage> cases = {
      {{"--ambient", "-1"}, "--ambient -1: must be >= 0"},
      {{"--exposure", "0"}, "--exposure 0: must be > 0"},
      {{"--exposure", "1e-40"}, "--exposure 1e-40: too close to 0 for a float"},
      {{"--exposure", "1e39"}, "--exposure 1e39: too large for a float"},
      {{"--radius", "nan"}, "--radius nan: must be finite"},
      {{"--intensity", "bright"}, "--intensity bright: expected a number"},
  };
  std::vector<std::string> messages;
  for (const OptionMessage& c : cases) {
    SCOPED_TRACE(c.expected);
    std::vector<std::string> args = renderArgs();
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--out", (dir / "o.png").string()});
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    messages.push_back(r.err);
  }
  EXPECT_NE(messages[0], messages[1]) << "--ambient -1 and --exposure 0 share one message";
  EXPECT_TRUE(listDirectory(dir.path()).empty());
}

// lavapipe's largest storage buffer is 128 MiB: at 4 bytes a pixel, 8192x4096 fits and 8193x4096
// does not. The error names --size, the value and the device's limit.
TEST(HostileOptions, ASizeBeyondTheDeviceNamesTheSizeAndTheLimit) {
  // 8193x4096 passes the CLI's own 16384 bound but not lavapipe's largest storage buffer; a GPU's
  // limits (the H100: 4 GiB buffers) hold it, and it renders there.
  const CliResult devices = runCli({"devices"});
  if (devices.out.rfind("0: ", 0) == 0 && devices.out.find(" (CPU, ") == std::string::npos)
    GTEST_SKIP() << "device 0 is no CPU device and holds an 8193x4096 frame (the limit is lavapipe's): "
                 << devices.out.substr(0, devices.out.find('\n'));
  ScratchDir dir;
  const CliResult r = runCli({"render", "--size", "8193x4096", "--frames", "1", "--lights", "1", "--technique",
                              "unified", "--out", (dir / "o.png").string()});
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--size 8193x4096"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("device's largest"), std::string::npos) << r.err;
  EXPECT_TRUE(listDirectory(dir.path()).empty());
}

// VK_LAYER_PATH replaces the loader's layer search: pointing it at an empty folder uninstalls
// the validation layer for the child. That is a broken installation, not bad input: exit 1.
TEST(HostileOptions, AMissingValidationLayerIsARuntimeFailure) {
  ScratchDir dir, noLayers;
  const char* old = std::getenv("VK_LAYER_PATH");
  const std::string saved = old ? old : "";
  ::setenv("VK_LAYER_PATH", noLayers.path().c_str(), 1);
  const CliResult r = runCli(with(renderArgs(), {"--out", (dir / "o.png").string()}));
  if (old) ::setenv("VK_LAYER_PATH", saved.c_str(), 1);
  else ::unsetenv("VK_LAYER_PATH");
  EXPECT_EQ(r.exitCode, kExitFailure) << r.err;
  EXPECT_NE(r.err.find("VK_LAYER_KHRONOS_validation"), std::string::npos) << r.err;
  EXPECT_TRUE(listDirectory(dir.path()).empty());
}

// The triangle with one KHR_lights_punctual point light of its own.
std::string triangleWithALight() {
  std::string scene = kTriangleGltf;
  scene.replace(scene.find("\"nodes\": [{\"mesh\": 0}]"), std::string("\"nodes\": [{\"mesh\": 0}]").size(),
                "\"nodes\": [{\"mesh\": 0}, {\"translation\": [0.2, 1, -0.2], \"extensions\": "
                "{\"KHR_lights_punctual\": {\"light\": 0}}}], "
                "\"extensions\": {\"KHR_lights_punctual\": {\"lights\": [{\"type\": \"point\", \"intensity\": 5}]}}, "
                "\"extensionsUsed\": [\"KHR_lights_punctual\"]");
  scene.replace(scene.find("\"scenes\": [{\"nodes\": [0]}]"), std::string("\"scenes\": [{\"nodes\": [0]}]").size(),
                "\"scenes\": [{\"nodes\": [0, 1]}]");
  return scene;
}

// --lights-file replaces the procedural lights, keeps the scene's own, says so in the banner, and
// refuses the options that only shape procedural lights (they used to be ignored silently).
TEST(HostileOptions, LightsFileKeepsTheScenesLightsAndRefusesProceduralOptions) {
  ScratchDir dir;
  const fs::path lights = dir / "lights.json";
  writeFile(lights, R"({"lights": [{"position": [0, 1, 0]}, {"position": [0.5, 1, 0]}]})");
  const fs::path scene = dir / "lit.gltf";
  writeFile(scene, triangleWithALight());
  CliResult r = runCli(with(renderArgs(), {"--scene", scene.string(), "--lights-file", lights.string(), "--out",
                                           (dir / "o.png").string()}));
  // renderArgs() passes --lights 4: refused with the file.
  EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("cannot be combined with --lights"), std::string::npos) << r.err;
  for (const char* option : {"--radius", "--intensity", "--attenuation", "--seed"}) {
    r = runCli({"render", "--size", "16x16", "--frames", "1", "--lights-file", lights.string(), option,
                std::string(option) == "--attenuation" ? "1,0,0" : "2", "--out", (dir / "o.png").string()});
    EXPECT_EQ(r.exitCode, kExitBadInput) << option << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("cannot be combined with ") + option), std::string::npos) << r.err;
  }
  EXPECT_TRUE(listDirectory(dir.path()) == (std::vector<std::string>{"lights.json", "lit.gltf"}));

  r = runCli({"render", "--validation", "--size", "16x16", "--frames", "1", "--technique", "unified", "--scene",
              scene.string(), "--lights-file", lights.string(), "--out", (dir / "o.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("3 lights"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lights: 2 from " + lights.string() + " + 1 from the scene"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace unilight::test
