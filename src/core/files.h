// Reading whole files and writing them atomically (a crash half-way never leaves a partial file).
#pragma once

#include <string>
#include <string_view>

namespace di {

// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

// The path standing for standard output wherever an output file is named.
inline constexpr std::string_view kStandardOutput = "-";

// Writes content to path through a temporary file beside the target and a rename, so readers see
// either the old file or the complete new one. A symlink is written through: its target (at the
// end of the chain, created if it does not exist yet) is replaced and the link stays. An existing
// file keeps its permission bits; a new one gets 0666 less the umask, as open() would give it.
// Anything that is neither a regular file nor absent (a directory, a device node, a FIFO, a
// socket) is refused, and so is a missing directory. "-" (kStandardOutput) writes to standard
// output instead. Throws InputError naming the path on any failure; the target is then unchanged.
void write_file_atomically(const std::string& path, std::string_view content);

// Throws InputError unless write_file_atomically(path) can be tried: "-", or a path (through
// symlinks) that is a regular file or absent, in a directory that exists. Call it before any work,
// so that a long run does not end on a path it could never write.
void check_output_path(const std::string& path);

// The path write_file_atomically replaces: `path` with its symlink chain followed.
std::string resolve_output_path(const std::string& path);

// True when both paths name the same existing file (same device and inode, through symlinks and
// hard links); false when either does not exist or is "-".
bool same_file(const std::string& a, const std::string& b);

// Writes to standard output; throws InputError when the write fails (a full disk, a closed pipe).
void write_standard_output(std::string_view content);

}  // namespace di
