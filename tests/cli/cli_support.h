// Helpers of the end-to-end tests of the domain-infer executable: run it, capture what it says.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/data_dir.h"
#include "core/files.h"

namespace di::cli_test {

struct Outcome {
  int status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("di-cli-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// A folder of the build tree for one test program's files, `name`-<pid>, created.
inline std::filesystem::path test_folder(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::path(DI_BINARY_DIR) / (name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// A fresh folder under the temporary directory, removed with everything in it when it goes.
class Scratch {
 public:
  explicit Scratch(const std::string& name) : dir_(temp_path(name)) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~Scratch() { std::filesystem::remove_all(dir_); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  std::string operator/(const std::string& file) const { return dir_ + "/" + file; }
  const std::string& path() const { return dir_; }

 private:
  std::string dir_;
};

// Runs domain-infer with `args` (shell words), capturing stdout, stderr and the exit status.
inline Outcome run(const std::string& args) {
  std::string err_file = temp_path("stderr");
  std::string cmd = std::string(DI_BINARY_DIR) + "/domain-infer " + args + " 2>" + err_file;
  Outcome r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr)
    return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.out.append(buf.data(), n);
  int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.err = di::read_file(err_file);
  std::filesystem::remove(err_file);
  return r;
}

// A file of the shipped data directory (core/data_dir.h): data/pddl/<rel>, data/<rel>.
inline std::string data(const std::string& rel) {
  return di::data_path("pddl/" + rel);
}

inline std::string shipped(const std::string& rel) {
  return di::data_path(rel);
}

inline void expect_usage_error(const std::string& args, const std::string& fragment) {
  const Outcome r = run(args);
  EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  EXPECT_NE(r.err.find("error: "), std::string::npos) << args << ": " << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << args << ": " << r.err;
}

}  // namespace di::cli_test
