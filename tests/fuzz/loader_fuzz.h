// The one body of every JSON loader's libFuzzer driver: any bytes either load or raise
// di::InputError (never a crash, a hang or another exception), and what loads is written and
// loads again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/json.h"

namespace di::fuzz {

// load(const Json&, const std::string& source) -> T; save(const T&) -> Json.
template <class Load, class Save>
int fuzz_loader(const std::uint8_t* data, std::size_t size, Load load, Save save) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto loaded = load(parse_json(text, "input"), "input");
    try {
      (void)load(save(loaded), "written");
    } catch (const InputError& e) {
      std::fprintf(stderr, "what loaded does not load again once written: %s\n", e.what());
      std::abort();
    }
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace di::fuzz
