// No partial output: writePng goes through a temporary file and a rename, so a reader sees the old
// file or the whole new one; failures throw Error(Io) and leave nothing behind; a CLI run that
// fails after parsing leaves an existing --out file byte-identical.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC  // private copy: the library may carry its own stb_image
#include <stb_image.h>

#include <poll.h>
#include <sys/inotify.h>

#include <climits>
#include <csignal>
#include <random>

#include "cli_test_util.h"
#include "unilight/unilight.h"

namespace unilight::test {
namespace {

Image gradientImage(uint32_t w, uint32_t h) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.resize(size_t(w) * h * 4);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = &image.rgba[(size_t(y) * w + x) * 4];
      p[0] = uint8_t(x * 255 / std::max(1u, w - 1));
      p[1] = uint8_t(y * 255 / std::max(1u, h - 1));
      p[2] = uint8_t((x * 7 + y * 13) & 255);
      p[3] = 255;
    }
  return image;
}

// A temporary of writePng: ".ul-XXXXXX" today, "<name>.tmp-XXXXXX" before.
bool isTempFile(const std::string& name) { return name.rfind(".ul-", 0) == 0 || name.find(".tmp-") != std::string::npos; }

bool hasTempFile(const fs::path& dir) {
  for (const std::string& n : listDirectory(dir))
    if (isTempFile(n)) return true;
  return false;
}

TEST(WritePng, WritesADecodablePngAndNoTempFileRemains) {
  ScratchDir dir;
  const Image image = gradientImage(37, 21);
  const fs::path path = dir / "image.png";
  writePng(image, path.string());
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"image.png"});
  EXPECT_FALSE(hasTempFile(dir.path()));

  int w = 0, h = 0, channels = 0;
  stbi_uc* decoded = stbi_load(path.c_str(), &w, &h, &channels, 4);
  ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 37);
  EXPECT_EQ(h, 21);
  EXPECT_TRUE(std::equal(image.rgba.begin(), image.rgba.end(), decoded)) << "pixels differ after a round trip";
  stbi_image_free(decoded);
}

TEST(WritePng, ReplacesAnExistingFileWhole) {
  ScratchDir dir;
  const fs::path path = dir / "image.png";
  writeFile(path, "old contents");
  writePng(gradientImage(8, 8), path.string());
  const std::string bytes = readFile(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"image.png"});
}

// Expects writePng(image, path) to throw Error(Io) naming the path.
void expectIoError(const Image& image, const std::string& path) {
  try {
    writePng(image, path);
    ADD_FAILURE() << "no error writing " << path;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "message does not name the path: " << e.what();
  }
}

TEST(WritePng, MissingDirectoryThrowsIoAndLeavesNoFile) {
  ScratchDir dir;
  const fs::path path = dir / "no-such-dir" / "image.png";
  expectIoError(gradientImage(8, 8), path.string());
  EXPECT_FALSE(fs::exists(dir / "no-such-dir"));
  EXPECT_TRUE(listDirectory(dir.path()).empty()) << joined(listDirectory(dir.path()));
}

TEST(WritePng, DirectoryPathThrowsIoAndLeavesNoFile) {
  ScratchDir dir;
  const fs::path target = dir / "a-directory";
  fs::create_directory(target);
  expectIoError(gradientImage(8, 8), target.string());
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_TRUE(fs::is_empty(target));
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"a-directory"}) << "left behind: "
                                                                               << joined(listDirectory(dir.path()));
}

TEST(WritePng, ReadOnlyDirectoryThrowsIoAndKeepsTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  ScratchDir dir;
  const fs::path path = dir / "image.png";
  writeFile(path, "old contents");
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  expectIoError(gradientImage(8, 8), path.string());
  fs::permissions(dir.path(), fs::perms::owner_all);
  EXPECT_EQ(readFile(path), "old contents");
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"image.png"});
}

TEST(WritePng, EmptyImageThrowsInvalidArgument) {
  ScratchDir dir;
  const fs::path path = dir / "image.png";
  Image bad = gradientImage(8, 8);
  bad.rgba.pop_back();  // size does not match width x height x 4
  for (const Image& image : {Image{}, bad}) {
    try {
      writePng(image, path.string());
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
    }
  }
  EXPECT_TRUE(listDirectory(dir.path()).empty());
}

// The temporary file must be created fresh (unique name, O_EXCL), never opened through whatever
// already sits at a predictable name: here a symlink at "<path>.tmp-<pid>", the name writePng
// uses today, planted as another writer (a second thread, or another user in a shared directory)
// could. Writing through it would overwrite the file it points to; two threads of one process
// writing one path would share the same temporary file and could rename a mix of both images.
TEST(WritePng, DoesNotWriteThroughAnEntryAtItsTemporaryName) {
  ScratchDir dir;
  const fs::path path = dir / "image.png";
  const fs::path victim = dir / "victim.txt";
  writeFile(victim, "precious");
  const fs::path planted = dir / ("image.png.tmp-" + std::to_string(::getpid()));
  fs::create_symlink(victim, planted);
  try {
    writePng(gradientImage(8, 8), path.string());
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io) << e.what();  // refusing is fine; clobbering is not
  }
  EXPECT_EQ(readFile(victim), "precious") << "writePng wrote the PNG through " << planted;
}

// A SIGTERM or SIGINT while the temporary file exists removes it (and still ends the process by
// the signal). The parent watches the folder with inotify and signals the writer the moment a
// temporary appears, so the signal lands inside the write window: a 1024x1024 noise image is
// about 4 MB of PNG to write and fsync.
TEST(WritePng, SignalDuringTheWriteLeavesNoTemporaryFile) {
  ScratchDir dir;
  Image image;
  image.width = image.height = 1024;
  image.rgba.resize(size_t(image.width) * image.height * 4);
  std::mt19937 random(7);
  for (auto& byte : image.rgba) byte = uint8_t(random());
  const fs::path path = dir / "image.png";
  int leftovers = 0, signalled = 0;
  for (int trial = 0; trial < 2; ++trial) {
    const int sig = trial % 2 ? SIGINT : SIGTERM;
    int watch = ::inotify_init1(IN_NONBLOCK);
    ASSERT_GE(watch, 0);
    ASSERT_GE(::inotify_add_watch(watch, dir.path().c_str(), IN_CREATE), 0);
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        for (;;) writePng(image, path.string());
      } catch (...) {
      }
      ::_exit(3);
    }
    bool sent = false;
    alignas(inotify_event) char events[sizeof(inotify_event) + NAME_MAX + 1];
    pollfd p{watch, POLLIN, 0};
    while (!sent && ::poll(&p, 1, 20000) > 0) {
      ssize_t n = ::read(watch, events, sizeof(events));
      for (char* e = events; n > 0 && e < events + n;) {
        auto* event = reinterpret_cast<inotify_event*>(e);
        if (event->len > 0 && isTempFile(event->name) && !sent) {
          ::kill(pid, sig);
          sent = true;
        }
        e += sizeof(inotify_event) + event->len;
      }
    }
    ::close(watch);
    if (!sent) ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(sent) << "no temporary file appeared in 20 s";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "the writer did not die of signal " << sig;
    ++signalled;
    for (const std::string& n : listDirectory(dir.path()))
      if (isTempFile(n)) {
        ++leftovers;
        fs::remove(dir / n);
      }
  }
  EXPECT_EQ(leftovers, 0) << leftovers << " of " << signalled << " interrupted writes left a temporary file";
}

// ---- CLI -----------------------------------------------------------------------------------------

TEST(CliOutput, SuccessfulRunLeavesOnlyTheImage) {
  ScratchDir dir;
  const fs::path out = dir / "frame.png";
  const CliResult r = runCli({"render", "--validation", "--size", "64x48", "--frames", "1", "--lights", "8",
                              "--technique", "unified", "--out", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"frame.png"});
  int w = 0, h = 0, channels = 0;
  ASSERT_TRUE(stbi_info(out.c_str(), &w, &h, &channels)) << stbi_failure_reason();
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 48);
}

TEST(CliOutput, RunFailingAfterParsingLeavesTheExistingOutputUntouched) {
  ScratchDir dir;
  const fs::path out = dir / "frame.png";
  // A previous good image at --out.
  ASSERT_EQ(runCli({"render", "--size", "64x48", "--frames", "1", "--lights", "8", "--technique", "unified",
                    "--out", out.string()})
                .exitCode,
            0);
  const std::string before = readFile(out);
  ASSERT_FALSE(before.empty());
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--attenuation", "0,0,0"}, std::vector<std::string>{"--radius", "-3"},
        std::vector<std::string>{"--camera", "0,0,0:0,0,0:60"}}) {
    std::vector<std::string> args = {"render", "--validation", "--size", "64x48", "--frames", "1",
                                     "--lights", "8", "--technique", "unified", "--out", out.string()};
    args.insert(args.end(), bad.begin(), bad.end());
    const CliResult r = runCli(args);
    EXPECT_NE(r.exitCode, 0) << bad[0] << " " << bad[1] << ": accepted";
    EXPECT_EQ(readFile(out), before) << bad[0] << " " << bad[1] << ": --out was modified";
    EXPECT_EQ(listDirectory(dir.path()), std::vector<std::string>{"frame.png"})
        << bad[0] << " " << bad[1] << ": left behind " << joined(listDirectory(dir.path()));
  }
}

}  // namespace
}  // namespace unilight::test
