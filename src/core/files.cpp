#include "core/files.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/input_limits.h"

namespace di {

namespace {

namespace fs = std::filesystem;

// Symlink chains longer than this are loops (Linux gives up at 40 too).
constexpr int kMaxSymlinks = 40;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(SourceLocation{path, 0, 0}, what);
}

std::string system_error(int err) {
  return std::strerror(err);
}

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode))
    return "a directory";
  if (S_ISCHR(mode))
    return "a character device";
  if (S_ISBLK(mode))
    return "a block device";
  if (S_ISFIFO(mode))
    return "a FIFO";
  if (S_ISSOCK(mode))
    return "a socket";
  return "a special file";
}

// What write_file_atomically will replace, found once for both the check and the write.
struct Target {
  std::string path;  // symlinks followed
  bool exists = false;
  mode_t mode = 0;  // permission bits of the existing file
};

Target find_target(const std::string& path) {
  if (path.empty())
    throw InputError("an output path is empty");
  // What the path names once every link is followed, also a link the loop below cannot follow
  // by name (/dev/stdout -> /proc/self/fd/1 -> "pipe:[123]").
  struct stat followed {};
  if (::stat(path.c_str(), &followed) == 0 && !S_ISREG(followed.st_mode)) {
    struct stat out {};
    const bool is_stdout = ::fstat(STDOUT_FILENO, &out) == 0 && out.st_dev == followed.st_dev &&
                           out.st_ino == followed.st_ino;
    fail(path,
         fmt::format("is {}, not a regular file: refusing to replace it{}",
                     file_kind(followed.st_mode),
                     is_stdout ? " (it is this command's standard output: give - instead)" : ""));
  }
  Target t;
  t.path = path;
  for (int links = 0;; ++links) {
    struct stat st {};
    if (::lstat(t.path.c_str(), &st) != 0) {
      if (errno != ENOENT)
        fail(path, "cannot inspect: " + system_error(errno));
      break;  // absent: a new file (also the target of a dangling symlink)
    }
    if (S_ISLNK(st.st_mode)) {
      if (links == kMaxSymlinks)
        fail(path, "too many levels of symbolic links");
      std::string buffer(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1, '\0');
      const ssize_t n = ::readlink(t.path.c_str(), buffer.data(), buffer.size());
      if (n < 0)
        fail(path, "cannot read the symbolic link: " + system_error(errno));
      buffer.resize(static_cast<std::size_t>(n));
      fs::path next(buffer);
      t.path =
          next.is_absolute() ? next.string() : (fs::path(t.path).parent_path() / next).string();
      continue;
    }
    if (!S_ISREG(st.st_mode)) {
      const std::string what = t.path == path ? "is" : "links to " + t.path + ", which is";
      fail(path, fmt::format("{} {}, not a regular file: refusing to replace it", what,
                             file_kind(st.st_mode)));
    }
    t.exists = true;
    t.mode = st.st_mode & 07777;
    break;
  }
  const fs::path dir = fs::path(t.path).has_parent_path() ? fs::path(t.path).parent_path() : ".";
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    fail(path, "cannot write: directory '" + dir.string() + "' does not exist");
  return t;
}

mode_t new_file_mode() {
  // umask can only be read by setting it; set it straight back.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

void write_all(int fd, std::string_view content, const std::string& path) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      fail(path, "write failed: " + system_error(errno));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    fail(path, "cannot open: " + system_error(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    fail(path, "cannot inspect: " + system_error(errno));
  if (S_ISDIR(st.st_mode))
    fail(path, "is a directory, not a file");
  // A regular file's size is known before reading; a FIFO or device is read up to the cap.
  if (S_ISREG(st.st_mode))
    check_input_size(static_cast<std::size_t>(st.st_size), path);
  std::string content;
  if (S_ISREG(st.st_mode))
    content.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      fail(path, "read failed: " + system_error(errno));
    }
    if (n == 0)
      break;
    check_input_size(content.size() + static_cast<std::size_t>(n), path);
    content.append(buffer, static_cast<std::size_t>(n));
  }
  return content;
}

std::string resolve_output_path(const std::string& path) {
  return path == kStandardOutput ? path : find_target(path).path;
}

void check_output_path(const std::string& path) {
  if (path != kStandardOutput)
    (void)find_target(path);
}

bool same_file(const std::string& a, const std::string& b) {
  if (a == kStandardOutput || b == kStandardOutput)
    return false;
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

void write_standard_output(std::string_view content) {
  if (std::fwrite(content.data(), 1, content.size(), stdout) != content.size() ||
      std::fflush(stdout) != 0) {
    const int err = errno;
    std::clearerr(stdout);  // reported here; main's final check need not report it again
    throw InputError("standard output: write failed: " + system_error(err));
  }
}

void write_file_atomically(const std::string& path, std::string_view content) {
  if (path == kStandardOutput) {
    write_standard_output(content);
    return;
  }
  const Target target = find_target(path);
  const fs::path dir =
      fs::path(target.path).has_parent_path() ? fs::path(target.path).parent_path() : ".";
  std::string tmpl =
      (dir / ("." + fs::path(target.path).filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    fail(path, "cannot create a temporary file: " + system_error(errno));
  try {
    write_all(fd, content, path);
    if (::fchmod(fd, target.exists ? target.mode : new_file_mode()) != 0)
      fail(path, "cannot set the file mode: " + system_error(errno));
    if (::fsync(fd) != 0)
      fail(path, "write failed: " + system_error(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail(path, "write failed: " + system_error(err));
  }
  if (std::rename(tmpl.c_str(), target.path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail(path, "cannot replace: " + system_error(err));
  }
  // Make the rename itself durable; a failure here leaves the new file in place, so it is no error.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir_fd >= 0) {
    (void)::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace di
