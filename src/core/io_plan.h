// The input/output plan of one command: every path it will read or write, declared before any
// work and checked together, so that no command overwrites an input, writes where it cannot, or
// fails after a long run on an output it could never write. Outputs are then written atomically:
// a file through write_file_atomically, a folder staged beside its target and renamed into place
// (StagedFolder), so a failure half-way leaves nothing behind.
//
// What check() refuses (an InputError naming the flags and paths):
//   - an output that is no regular file (a directory, a FIFO, a device: also /dev/stdout on a
//     pipe, with the hint to write "-"), or in a directory that does not exist or that this user
//     cannot write into;
//   - an output that is an input (same device and inode: through symlinks and hard links), or an
//     input inside an output folder, or a file of an output folder that is an input;
//   - two outputs that are the same file, or more than one to standard output, or one when the
//     command's own --json report takes standard output;
//   - an output folder that exists and holds anything but the files the command writes into it
//     (replacing it would delete them).
#pragma once

#include <string>
#include <vector>

namespace di {

class IoPlan {
 public:
  // `label` names the path in messages: a flag ("--demo", "-o") or a positional ("scene").
  void input(const std::string& label, const std::string& path);
  void output(const std::string& label, const std::string& path);
  // A folder the command writes whole with these files (StagedFolder): it replaces the folder.
  void output_folder(const std::string& label, const std::string& path,
                     std::vector<std::string> files);
  // Files that the command writes one by one into a folder it keeps (created when absent), such as
  // evaluate's results: other files there are left alone.
  void output_files_in(const std::string& label, const std::string& folder,
                       std::vector<std::string> files);
  // Standard output is taken by the command's own report (--json).
  void take_standard_output(const std::string& label);

  // Empty paths are not part of the plan (an optional flag not given). Throws InputError.
  void check() const;

 private:
  struct Path {
    std::string label;
    std::string path;
  };
  struct Folder {
    std::string label;
    std::string path;
    std::vector<std::string> files;
    bool replaced = true;  // output_folder; false for output_files_in
  };
  std::vector<Path> inputs_;
  std::vector<Path> outputs_;
  std::vector<Folder> folders_;
  std::string stdout_taken_by_;
};

// A folder written whole: files go into a hidden temporary sibling of `path`, and commit() puts
// it in place of `path` (an atomic exchange when `path` exists, then the old one is removed).
// Destroyed without commit(), the temporary folder is removed and `path` is untouched.
class StagedFolder {
 public:
  explicit StagedFolder(std::string path);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where to write `name` now (inside the temporary folder).
  std::string file(const std::string& name) const;
  const std::string& path() const { return path_; }
  void commit();

 private:
  std::string path_;     // the target (symlinks followed)
  std::string staging_;  // the temporary sibling; empty once committed
};

// An exclusive claim on a folder for as long as the object lives (flock on `folder`/.lock, which
// holds the owner's pid): a second command that wants the same folder is refused at once with an
// InputError naming the owner, instead of both writing and one losing its work. The lock goes with
// the process, also when it is killed.
class FolderLock {
 public:
  FolderLock(const std::string& folder, const std::string& label);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace di
