#include "core/loaders/file_access.h"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <fmt/format.h>

#include "unilight/error.h"

namespace unilight::loaders {

namespace fs = std::filesystem;

namespace {

// Reads an opened descriptor whole after checking it is a regular file of at most maxBytes;
// returns an empty string or why not (tooLarge says which kind of why).
std::string readOpened(int fd, uint64_t maxBytes, std::vector<uint8_t>& out, bool* tooLarge = nullptr) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fmt::format("cannot stat: {}", std::strerror(errno));
  // A directory, FIFO or device could block or never end; only plain files are scene files.
  if (!S_ISREG(st.st_mode)) return "not a regular file";
  if (uint64_t(st.st_size) > maxBytes) {
    if (tooLarge) *tooLarge = true;
    return fmt::format("the file is {} bytes, more than the limit of {}", st.st_size, maxBytes);
  }
  out.resize(size_t(st.st_size));
  size_t done = 0;
  while (done < out.size()) {
    ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fmt::format("read {} of {} bytes", done, out.size());
    done += size_t(n);
  }
  return {};
}

class Descriptor {
 public:
  explicit Descriptor(int fd = -1) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  void reset(int fd) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

constexpr int kFileFlags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY;

// openat2 beneath dirFd; -1 with errno (ENOSYS where the kernel lacks it).
int openBeneath(int dirFd, const std::string& relative) {
#ifdef SYS_openat2
  open_how how{};
  how.flags = kFileFlags;
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  return int(::syscall(SYS_openat2, dirFd, relative.c_str(), &how, sizeof(how)));
#else
  errno = ENOSYS;
  return -1;
#endif
}

// The fallback: one component at a time, O_NOFOLLOW throughout, '..' back up the walked
// components only. ELOOP (a symlink) means outside.
int openByWalking(int dirFd, const std::string& relative) {
  std::vector<std::string> parts;
  for (size_t start = 0; start <= relative.size();) {
    size_t end = relative.find('/', start);
    if (end == std::string::npos) end = relative.size();
    std::string part = relative.substr(start, end - start);
    if (part == "..") {
      if (parts.empty()) {
        errno = EXDEV;
        return -1;
      }
      parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    start = end + 1;
  }
  if (parts.empty()) {
    errno = EISDIR;
    return -1;
  }
  Descriptor current(::fcntl(dirFd, F_DUPFD_CLOEXEC, 0));
  if (current.get() < 0) return -1;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    int next = ::openat(current.get(), parts[i].c_str(), O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0) return -1;
    current.reset(next);
  }
  return ::openat(current.get(), parts.back().c_str(), kFileFlags | O_NOFOLLOW);
}

}  // namespace

std::vector<uint8_t> readWholeFile(const std::string& path, uint64_t maxBytes) {
  Descriptor fd(::open(path.c_str(), kFileFlags));
  if (fd.get() < 0) throw Error(ErrorKind::Io, fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  std::vector<uint8_t> bytes;
  bool tooLarge = false;
  std::string problem = readOpened(fd.get(), maxBytes, bytes, &tooLarge);
  if (tooLarge) throw Error(ErrorKind::InvalidFile, fmt::format("{}: {}", path, problem));
  if (!problem.empty()) throw Error(ErrorKind::Io, fmt::format("{}: {}", path, problem));
  return bytes;
}

namespace {

// tinygltf's dlib::from_hex: anything but a hex digit decodes as 0.
unsigned char fromHex(unsigned char ch) {
  if (ch <= '9' && ch >= '0') return ch - '0';
  if (ch <= 'f' && ch >= 'a') return ch - 'a' + 10;
  if (ch <= 'F' && ch >= 'A') return ch - 'A' + 10;
  return 0;
}

}  // namespace

std::string decodeUriLikeTinygltf(const std::string& uri) {
  std::string decoded;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      decoded += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      auto hi = fromHex(static_cast<unsigned char>(uri[i + 1]));
      auto lo = fromHex(static_cast<unsigned char>(uri[i + 2]));
      decoded += static_cast<char>((hi << 4) | lo);
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  return decoded;
}

std::string unsafeRelativeUriReason(const std::string& path) {
  if (path.empty()) return "is empty";
  if (path.find('\0') != std::string::npos) return "contains a NUL byte";
  if (path.front() == '/' || path.front() == '\\') return "is an absolute path";
  // "C:\..." or "file://...", "http://...": schemes and drive letters are not relative paths.
  if (path.find(':') != std::string::npos) return "has a scheme or drive letter (':')";
  if (path.find('\\') != std::string::npos) return "contains a backslash";
  if (path.front() == '~') return "starts with '~'";
  // Walk the components: ".." may step back only into a folder the path entered before.
  int depth = 0;
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    std::string_view part(path.data() + start, end - start);
    if (part == "..") {
      if (--depth < 0) return "escapes the scene folder with '..'";
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    start = end + 1;
  }
  if (depth == 0) return "names the scene folder itself, not a file";
  return {};
}

SceneFolder::SceneFolder(const std::string& folder) {
  if (folder.empty()) return;
  std::error_code ec;
  root_ = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) {
    root_.clear();
    return;
  }
  fd_ = ::open(root_.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) root_.clear();
}

SceneFolder::~SceneFolder() {
  if (fd_ >= 0) ::close(fd_);
}

SceneFolder::SceneFolder(SceneFolder&& other) noexcept : root_(std::move(other.root_)), fd_(other.fd_) {
  other.fd_ = -1;
  other.root_.clear();
}

SceneFolder& SceneFolder::operator=(SceneFolder&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    root_ = std::move(other.root_);
    fd_ = other.fd_;
    other.fd_ = -1;
    other.root_.clear();
  }
  return *this;
}

SceneFolder::Read SceneFolder::readBeneath(const std::string& relative, uint64_t maxBytes) const {
  Read result;
  if (fd_ < 0 || relative.empty()) return result;
  int fd = openBeneath(fd_, relative);
  if (fd < 0 && (errno == ENOSYS || errno == EPERM)) fd = openByWalking(fd_, relative);  // EPERM: seccomp
  if (fd < 0) {
    int err = errno;
    if (err == ENOENT || err == ENOTDIR) result.status = Status::Missing;
    else if (err == EXDEV || err == ELOOP) result.status = Status::Outside;
    else {
      result.status = Status::Failed;
      result.error = fmt::format("cannot open: {}", std::strerror(err));
    }
    return result;
  }
  Descriptor opened(fd);
  result.error = readOpened(opened.get(), maxBytes, result.bytes);
  result.status = result.error.empty() ? Status::Ok : Status::Failed;
  if (!result.error.empty()) result.bytes.clear();
  return result;
}

}  // namespace unilight::loaders
