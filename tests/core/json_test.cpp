#include "core/json.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"

namespace {

TEST(Json, FormatTagIsCheckedByKindAndVersion) {
  di::Json ok = {{"format", di::format_tag("scores", 1)}};
  EXPECT_EQ(ok["format"], "domain-infer/scores@1");
  EXPECT_NO_THROW(di::check_format(ok, "scores", 1, "s.json"));
  EXPECT_THROW(di::check_format(ok, "scores", 2, "s.json"), di::InputError);
  EXPECT_THROW(di::check_format(ok, "scene", 1, "s.json"), di::InputError);
  EXPECT_THROW(di::check_format(di::Json::array(), "scores", 1, "s.json"), di::InputError);
  EXPECT_THROW(di::check_format(di::Json::object(), "scores", 1, "s.json"), di::InputError);
}

TEST(Json, SyntaxErrorIsAnInputErrorNamingTheSource) {
  try {
    di::parse_json("{\"a\": ", "broken.json");
    FAIL() << "expected an InputError";
  } catch (const di::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
  EXPECT_EQ(di::parse_json("{\"a\": 1}", "x")["a"], 1);
}

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferentSequence) {
  di::Rng a(7), b(7), c(8);
  std::vector<std::int64_t> xa, xb, xc;
  for (int i = 0; i < 20; ++i) {
    xa.push_back(a.uniform_int(0, 1000000));
    xb.push_back(b.uniform_int(0, 1000000));
    xc.push_back(c.uniform_int(0, 1000000));
  }
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
}

}  // namespace
