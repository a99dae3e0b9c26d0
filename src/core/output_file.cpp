#include "core/output_file.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace unilight::core {

namespace fs = std::filesystem;

// ---- the signal handler's table of live temporaries ---------------------------------------------

namespace {

// A fixed table, so the handler touches no heap and no lock: a slot is free (0), being filled (1)
// or holds the path of a live temporary (2). 128 covers --technique all and bench's files; a
// temporary that finds the table full is still removed on every path but a signal.
constexpr int kLiveSlots = 128;
constexpr int kSlotFree = 0, kSlotFilling = 1, kSlotLive = 2;
struct LiveSlot {
  std::atomic<int> state{kSlotFree};
  char path[PATH_MAX];
};
LiveSlot gLive[kLiveSlots];

extern "C" void unlinkLiveTemporaries(int signal) {
  for (LiveSlot& slot : gLive)
    if (slot.state.load(std::memory_order_acquire) == kSlotLive) ::unlink(slot.path);
  // Die of the signal as the process would have without us (exit status, core dumps, parents).
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

// Installed the first time a temporary is made, and only over the default action: a program
// that handles or ignores these signals itself keeps its choice.
void installHandlerOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : {SIGINT, SIGTERM}) {
      struct sigaction current {};
      if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
      struct sigaction action {};
      action.sa_handler = unlinkLiveTemporaries;
      sigemptyset(&action.sa_mask);
      sigaddset(&action.sa_mask, SIGINT);
      sigaddset(&action.sa_mask, SIGTERM);
      ::sigaction(signal, &action, nullptr);
    }
  });
}

int registerLive(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kLiveSlots; ++i) {
    int expected = kSlotFree;
    if (gLive[i].state.compare_exchange_strong(expected, kSlotFilling, std::memory_order_acq_rel)) {
      std::memcpy(gLive[i].path, path.c_str(), path.size() + 1);
      gLive[i].state.store(kSlotLive, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void unregisterLive(int slot) {
  if (slot >= 0) gLive[slot].state.store(kSlotFree, std::memory_order_release);
}

// SIGINT and SIGTERM held off while a temporary is created and entered in the table, so none is
// ever on disk without being in it.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

 private:
  sigset_t previous_;
};

const char* fileTypeName(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

bool writeAll(int fd, const std::vector<uint8_t>& bytes) {
  size_t written = 0;
  while (written < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) {
      errno = EIO;
      return false;
    }
    written += size_t(n);
  }
  return true;
}

}  // namespace

// ---- the set ------------------------------------------------------------------------------------

OutputSet::OutputSet(std::string option, std::vector<std::string> inputs)
    : option_(std::move(option)), inputs_(std::move(inputs)) {}

OutputSet::~OutputSet() { discard(); }

std::string OutputSet::unwritableReason(const std::string& path) const {
  if (path.empty()) return "the path is empty";
  const fs::path p(path);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") return "names a folder, not a file";
  if (name.size() > NAME_MAX)
    return fmt::format("the file name is {} bytes, longer than the {} (NAME_MAX) a file name may have", name.size(),
                       NAME_MAX);
  struct stat target {};
  if (::lstat(path.c_str(), &target) == 0) {
    // Renaming onto /dev/null or a FIFO would replace it; onto a symlink, replace the link.
    if (!S_ISREG(target.st_mode)) return fmt::format("is {}, not a regular file", fileTypeName(target.st_mode));
    for (const std::string& input : inputs_) {
      struct stat in {};
      if (!input.empty() && ::stat(input.c_str(), &in) == 0 && in.st_dev == target.st_dev &&
          in.st_ino == target.st_ino)
        return fmt::format("is the same file as the input {}", input);
    }
    return {};
  }
  if (errno != ENOENT && errno != ENOTDIR) return fmt::format("cannot be checked: {}", std::strerror(errno));
  // The target does not exist: the nearest folder on its way that does must be a folder (the
  // missing ones are created).
  for (fs::path dir = p.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) return fmt::format("{} is {}, not a folder", dir.string(), fileTypeName(st.st_mode));
      return {};
    }
    if (errno != ENOENT && errno != ENOTDIR)
      return fmt::format("{} cannot be checked: {}", dir.string(), std::strerror(errno));
    if (dir == dir.parent_path()) break;
  }
  return {};
}

void OutputSet::check(const std::string& path) const {
  std::string reason = unwritableReason(path);
  if (!reason.empty()) throw Error(ErrorKind::InvalidArgument, fmt::format("{} {}: {}", option_, path, reason));
}

void OutputSet::add(const std::string& path, const std::vector<uint8_t>& bytes) {
  auto fail = [&](const std::string& what) {
    discard();
    throw Error(ErrorKind::Io, fmt::format("{}: {}", path, what));
  };
  std::string reason = unwritableReason(path);
  if (!reason.empty()) fail(reason);
  const fs::path p(path);
  const fs::path folder = p.parent_path();
  if (createFolders_ && !folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) fail(fmt::format("cannot create the folder {}: {}", folder.string(), ec.message()));
  }
  Staged staged;
  staged.target = path;
  struct stat st {};
  staged.targetExisted = ::lstat(path.c_str(), &st) == 0;
  staged.temporary = (folder / ".ul-XXXXXX").string();
  int fd = -1;
  {
    SignalsHeld held;
    installHandlerOnce();
    // mkstemp: O_EXCL with a fresh name, never an existing entry or a link.
    fd = ::mkstemp(staged.temporary.data());
    // Absolute, so the handler finds it whatever the working directory is by then.
    std::error_code ec;
    if (fd >= 0) staged.slot = registerLive(fs::absolute(staged.temporary, ec).string());
  }
  if (fd < 0) fail(fmt::format("cannot create a temporary file in its folder: {}", std::strerror(errno)));
  staged_.push_back(staged);
  bool ok = writeAll(fd, bytes) && ::fchmod(fd, 0644) == 0 && ::fsync(fd) == 0;
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) fail(fmt::format("could not write the file: {}", std::strerror(err)));
  targets_.push_back(path);
}

void OutputSet::commit() {
  for (size_t i = 0; i < staged_.size(); ++i) {
    Staged& s = staged_[i];
    if (::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
      int err = errno;
      // Undo what can be undone: the targets this set created. Replaced files cannot come back.
      for (size_t j = 0; j < i; ++j)
        if (!staged_[j].targetExisted) ::unlink(staged_[j].target.c_str());
      staged_.erase(staged_.begin(), staged_.begin() + long(i));
      std::string target = s.target;
      discard();
      throw Error(ErrorKind::Io, fmt::format("{}: could not rename into place: {}", target, std::strerror(err)));
    }
    unregisterLive(s.slot);
    s.slot = -1;
    s.temporary.clear();
  }
  staged_.clear();
}

void OutputSet::discard() {
  for (Staged& s : staged_) {
    if (!s.temporary.empty()) ::unlink(s.temporary.c_str());
    unregisterLive(s.slot);
  }
  staged_.clear();
}

}  // namespace unilight::core

