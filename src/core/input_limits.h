// The bounds every input is read within, so that no file, however large, crashes domain-infer or
// takes the machine's memory:
//   - a size cap on every file read (read_file): 256 MB by default, set by the CLI's global
//     --max-input-mb; a larger file is a LimitError (exit 3) naming it and the cap;
//   - a memory estimate before work whose size follows from the input (a JSON document takes up to
//     kJsonBytesPerByte times its text once parsed): when it exceeds what the process may still
//     allocate (its address-space limit, ulimit -v, and the machine's available memory) the work is
//     refused with the figures, before it starts;
//   - a reserve of memory, released when an allocation first fails, so that the unwinding after
//     std::bad_alloc (which itself allocates: the JSON library's destructors do) can complete and
//     the failure is reported as a memory limit instead of aborting the process.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace di {

inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{256} << 20;

// The cap read_file keeps (bytes).
std::size_t max_input_bytes();
void set_max_input_bytes(std::size_t bytes);

// Throws LimitError naming `source` when `bytes` exceeds the cap.
void check_input_size(std::size_t bytes, const std::string& source);

// What the process may still allocate: the smaller of its address-space limit less what it maps
// now, and the machine's available memory; nullopt when neither is known.
std::optional<std::size_t> available_memory_bytes();

// Throws LimitError "<what> needs about N MB, more than the M MB this process can still allocate"
// when an estimate exceeds available_memory_bytes().
void check_memory_estimate(std::size_t bytes, const std::string& what);

// Bytes of memory a parsed JSON document takes per byte of its text, at most (measured on the
// project's formats: 20 to 25; kept with a margin).
inline constexpr std::size_t kJsonBytesPerByte = 30;
// check_memory_estimate for parsing `text_bytes` of JSON from `source`.
void check_parse_memory(std::size_t text_bytes, const std::string& source);

// Sets aside a reserve and a new-handler that, when an allocation first fails, releases it and
// throws std::bad_alloc. Idempotent; the CLI calls it at start-up.
void install_memory_reserve(std::size_t bytes = std::size_t{64} << 20);

}  // namespace di
