// Helpers shared by the learning tests: the standard vocabulary and its signature.
#pragma once

#include "tamp/vocabulary.h"

namespace di::learning::testing {

inline const tamp::Vocabulary& vocabulary() {
  return tamp::Vocabulary::standard();
}

inline const tamp::Signature& standard() {
  return vocabulary().signature();
}

}  // namespace di::learning::testing
