#include "core/input_limits.h"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

#include "core/error.h"

namespace di {

namespace {

std::atomic<std::size_t> g_max_input_bytes{kDefaultMaxInputBytes};

std::string megabytes(std::size_t bytes) {
  return fmt::format("{:.0f} MB", static_cast<double>(bytes) / (1 << 20));
}

// MemAvailable of /proc/meminfo, in bytes.
std::optional<std::size_t> machine_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:")
      return kb * 1024;
  }
  return std::nullopt;
}

// The address space the process maps now (the first field of /proc/self/statm, in pages).
std::optional<std::size_t> mapped_now() {
  std::ifstream in("/proc/self/statm");
  std::size_t pages = 0;
  if (!(in >> pages))
    return std::nullopt;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

void* g_reserve = nullptr;

void release_reserve_and_fail() {
  if (g_reserve != nullptr) {
    std::free(g_reserve);
    g_reserve = nullptr;
  }
  throw std::bad_alloc();
}

}  // namespace

std::size_t max_input_bytes() {
  return g_max_input_bytes.load();
}

void set_max_input_bytes(std::size_t bytes) {
  g_max_input_bytes.store(bytes);
}

void check_input_size(std::size_t bytes, const std::string& source) {
  const std::size_t cap = max_input_bytes();
  if (bytes > cap) {
    throw LimitError(SourceLocation{source, 0, 0},
                     fmt::format("input size limit: the file has {} bytes, more than the {} "
                                 "(--max-input-mb {}) an input may have",
                                 bytes, megabytes(cap), cap >> 20));
  }
}

std::optional<std::size_t> available_memory_bytes() {
  std::optional<std::size_t> out = machine_available();
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::size_t cap = static_cast<std::size_t>(limit.rlim_cur);
    const std::size_t used = mapped_now().value_or(0);
    const std::size_t left = cap > used ? cap - used : 0;
    out = out ? std::min(*out, left) : left;
  }
  return out;
}

void check_memory_estimate(std::size_t bytes, const std::string& what) {
  const std::optional<std::size_t> available = available_memory_bytes();
  if (available && bytes > *available) {
    throw LimitError(fmt::format(
        "memory limit: {} needs about {}, more than the {} this process can still allocate", what,
        megabytes(bytes), megabytes(*available)));
  }
}

void check_parse_memory(std::size_t text_bytes, const std::string& source) {
  // Small documents cannot matter; reading /proc for each would.
  if (text_bytes < (std::size_t{1} << 20))
    return;
  check_memory_estimate(text_bytes * kJsonBytesPerByte,
                        fmt::format("parsing {} ({})", source, megabytes(text_bytes)));
}

void install_memory_reserve(std::size_t bytes) {
  if (g_reserve != nullptr)
    return;
  // Untouched: it costs address space (what ulimit -v limits), not resident memory.
  g_reserve = std::malloc(bytes);
  std::set_new_handler(release_reserve_and_fail);
}

}  // namespace di
