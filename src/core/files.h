// Reading whole files and writing them atomically (a crash half-way never leaves a partial file).
#pragma once

#include <string>
#include <string_view>

namespace di {

// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

// Writes content to path through a temporary file in the same directory and a rename, so readers
// see either the old file or the complete new one. Throws InputError on failure.
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace di
