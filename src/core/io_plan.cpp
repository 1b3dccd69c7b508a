#include "core/io_plan.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>  // renameat2
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/files.h"

namespace di {

namespace {

namespace fs = std::filesystem;

bool is_stdout(const std::string& path) {
  return path == kStandardOutput;
}

fs::path canonical_or_weak(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path) : p;
}

// Whether `inner` lies inside folder `outer` (both canonical).
bool is_inside(const fs::path& inner, const fs::path& outer) {
  auto o = outer.begin();
  auto i = inner.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *i != *o)
      return false;
  }
  return i != inner.end();
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// The directory a new or replaced file at `target` (symlinks followed) is created in.
std::string directory_of(const std::string& target) {
  const fs::path p(target);
  return p.has_parent_path() ? p.parent_path().string() : ".";
}

void check_writable_directory(const std::string& label, const std::string& shown,
                              const std::string& dir) {
  if (::faccessat(AT_FDCWD, dir.c_str(), W_OK | X_OK, AT_EACCESS) != 0) {
    const int err = errno;
    throw InputError(fmt::format("{} {}: cannot write into the directory '{}': {}", label, shown,
                                 dir, std::strerror(err)));
  }
}

// An output file: writable as write_file_atomically will write it.
void check_output_file(const std::string& label, const std::string& path) {
  try {
    check_output_path(path);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{} {}", label, e.what()));
  }
  check_writable_directory(label, path, directory_of(resolve_output_path(path)));
}

// The file a write to `path` replaces (symlinks followed), or the path itself while its folder is
// still to be made (a file of an output folder).
std::string target_of(const std::string& path) {
  const fs::path parent = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
  return fs::is_directory(parent) ? resolve_output_path(path) : path;
}

[[noreturn]] void refuse_input_as_output(const std::string& out_label, const std::string& out,
                                         const std::string& in_label, const std::string& in) {
  throw InputError(fmt::format("{} {}: is also the input {} {}; refusing to overwrite an input",
                               out_label, out, in_label, in));
}

}  // namespace

void IoPlan::input(const std::string& label, const std::string& path) {
  if (!path.empty())
    inputs_.push_back({label, path});
}

void IoPlan::output(const std::string& label, const std::string& path) {
  if (!path.empty())
    outputs_.push_back({label, path});
}

void IoPlan::output_folder(const std::string& label, const std::string& path,
                           std::vector<std::string> files) {
  if (!path.empty())
    folders_.push_back({label, path, std::move(files), true});
}

void IoPlan::output_files_in(const std::string& label, const std::string& folder,
                             std::vector<std::string> files) {
  if (!folder.empty())
    folders_.push_back({label, folder, std::move(files), false});
}

void IoPlan::take_standard_output(const std::string& label) {
  stdout_taken_by_ = label;
}

void IoPlan::check() const {
  // Standard output: one taker at most.
  const Path* to_stdout = nullptr;
  for (const Path& out : outputs_) {
    if (!is_stdout(out.path))
      continue;
    if (!stdout_taken_by_.empty()) {
      throw InputError(
          fmt::format("{} -: {} prints to standard output already", out.label, stdout_taken_by_));
    }
    if (to_stdout) {
      throw InputError(fmt::format("{} - and {} -: only one output can go to standard output",
                                   to_stdout->label, out.label));
    }
    to_stdout = &out;
  }

  // Every file that will be written, with the label that named it.
  std::vector<Path> written;
  for (const Path& out : outputs_) {
    if (is_stdout(out.path))
      continue;
    check_output_file(out.label, out.path);
    written.push_back(out);
  }
  for (const Folder& folder : folders_) {
    if (is_stdout(folder.path))
      throw InputError(fmt::format("{} -: a folder cannot be standard output", folder.label));
    struct stat st {};
    const bool present = ::stat(folder.path.c_str(), &st) == 0;
    if (present && !S_ISDIR(st.st_mode)) {
      throw InputError(fmt::format("{} {}: exists and is not a folder; refusing to replace it",
                                   folder.label, folder.path));
    }
    const fs::path canonical = canonical_or_weak(folder.path);
    if (folder.replaced) {
      // The folder is replaced whole: it must be new, empty, or this command's own earlier output.
      if (present) {
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(folder.path, ec)) {
          const std::string name = e.path().filename().string();
          if (std::find(folder.files.begin(), folder.files.end(), name) == folder.files.end()) {
            throw InputError(fmt::format(
                "{} {}: the folder holds '{}', which this command does not write; refusing to "
                "replace it (give a new or empty folder)",
                folder.label, folder.path, name));
          }
        }
      }
      const fs::path parent = canonical.has_parent_path() ? canonical.parent_path() : fs::path(".");
      if (!fs::is_directory(parent)) {
        throw InputError(fmt::format("{} {}: cannot write: directory '{}' does not exist",
                                     folder.label, folder.path, parent.string()));
      }
      check_writable_directory(folder.label, folder.path, parent.string());
      for (const Path& in : inputs_) {
        if (exists(in.path) && is_inside(canonical_or_weak(in.path), canonical)) {
          throw InputError(fmt::format(
              "{} {}: the input {} {} lies in this folder, which is replaced; refusing to "
              "overwrite an input",
              folder.label, folder.path, in.label, in.path));
        }
      }
    } else {
      const fs::path parent = canonical.has_parent_path() ? canonical.parent_path() : fs::path(".");
      if (present) {
        check_writable_directory(folder.label, folder.path, folder.path);
      } else if (!fs::is_directory(parent)) {
        throw InputError(fmt::format("{} {}: cannot write: directory '{}' does not exist",
                                     folder.label, folder.path, parent.string()));
      } else {
        check_writable_directory(folder.label, folder.path, parent.string());
      }
    }
    for (const std::string& name : folder.files) {
      const std::string file = (fs::path(folder.path) / name).string();
      // A file of a replaced folder goes with the rename; one updated in place is written by
      // write_file_atomically, which needs a regular file or nothing there.
      if (!folder.replaced && present) {
        try {
          check_output_path(file);
        } catch (const InputError& e) {
          throw InputError(fmt::format("{} {}: {}", folder.label, folder.path, e.what()));
        }
      }
      written.push_back({folder.label + " " + folder.path + ":", file});
    }
  }

  // No written file is an input, and none is written twice.
  for (std::size_t i = 0; i < written.size(); ++i) {
    const Path& out = written[i];
    for (const Path& in : inputs_) {
      if (is_stdout(in.path))
        continue;
      if (same_file(out.path, in.path))
        refuse_input_as_output(out.label, out.path, in.label, in.path);
    }
    for (std::size_t k = 0; k < i; ++k) {
      const Path& other = written[k];
      if (same_file(out.path, other.path) ||
          canonical_or_weak(target_of(out.path)) == canonical_or_weak(target_of(other.path))) {
        throw InputError(fmt::format("{} {} and {} {} name the same file", other.label, other.path,
                                     out.label, out.path));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// StagedFolder

StagedFolder::StagedFolder(std::string path) {
  if (path.empty())
    throw InputError("an output folder path is empty");
  std::error_code ec;
  fs::path target = fs::is_symlink(path, ec) ? fs::canonical(path, ec) : fs::path(path);
  if (ec)
    target = path;
  path_ = target.string();
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    const int err = errno;
    throw InputError(
        SourceLocation{path, 0, 0},
        std::string("cannot create a temporary folder beside it: ") + std::strerror(err));
  }
  staging_ = tmpl;
}

StagedFolder::~StagedFolder() {
  if (!staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

std::string StagedFolder::file(const std::string& name) const {
  return (fs::path(staging_) / name).string();
}

void StagedFolder::commit() {
  if (staging_.empty())
    return;
  // The new folder gets the mode a new folder would get, not mkdtemp's 0700.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(staging_.c_str(), 0777 & ~mask);
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) != 0) {
      const int err = errno;
      throw InputError(SourceLocation{path_, 0, 0},
                       std::string("cannot replace the folder: ") + std::strerror(err));
    }
    ::chmod(path_.c_str(), st.st_mode & 07777);
    std::error_code ec;
    fs::remove_all(staging_, ec);  // the old folder, now at the staging path
  } else if (std::rename(staging_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    throw InputError(SourceLocation{path_, 0, 0},
                     std::string("cannot create the folder: ") + std::strerror(err));
  }
  staging_.clear();
}

// ---------------------------------------------------------------------------------------------
// FolderLock

FolderLock::FolderLock(const std::string& folder, const std::string& label) {
  const std::string path = (fs::path(folder) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int err = errno;
    throw InputError(fmt::format("{} {}: cannot create the lock file {}: {}", label, folder, path,
                                 std::strerror(err)));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char owner[32] = {};
    const ssize_t n = ::pread(fd_, owner, sizeof owner - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw InputError(fmt::format(
          "{} {}: another process{} is writing into this folder; wait for it, or give another "
          "folder",
          label, folder,
          n > 0 ? fmt::format(" (pid {})", std::string(owner, std::strlen(owner)))
                : std::string()));
    }
    throw InputError(
        fmt::format("{} {}: cannot lock {}: {}", label, folder, path, std::strerror(err)));
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0)
    (void)::pwrite(fd_, pid.data(), pid.size(), 0);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0)
    ::close(fd_);  // releases the lock; the file stays, harmless
}

}  // namespace di
