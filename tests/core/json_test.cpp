#include "core/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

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

TEST(Json, NumberOutOfRangeIsAnInputError) {
  try {
    di::parse_json("{\"x\": 1e999}", "huge.json");
    FAIL() << "expected an InputError";
  } catch (const di::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.json: invalid JSON"), std::string::npos) << e.what();
  }
}

// what field::... throws for j ("" when it does not).
std::string field_error(const std::function<void()>& read) {
  try {
    read();
  } catch (const di::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Json, FieldReadersNameTheField) {
  const di::Json j = {{"n", 1.5}, {"i", 3}, {"s", "x"}, {"nan", NAN}};
  EXPECT_EQ(di::field::number(di::field::member(j, "n", "f.json"), "f.json: n"), 1.5);
  EXPECT_EQ(di::field::integer(j["i"], "f.json: i"), 3);
  EXPECT_EQ(di::field::text(j["s"], "f.json: s"), "x");
  EXPECT_EQ(field_error([&] { di::field::member(j, "m", "f.json"); }), "f.json: missing field 'm'");
  EXPECT_EQ(field_error([&] { di::field::member(di::Json::array(), "m", "f.json"); }),
            "f.json: missing field 'm'");
  EXPECT_EQ(field_error([&] { di::field::number(j["s"], "f.json: s"); }),
            "f.json: s: expected a number");
  EXPECT_EQ(field_error([&] { di::field::number(j["nan"], "f.json: nan"); }),
            "f.json: nan: not a finite number");
  EXPECT_EQ(field_error([&] { di::field::integer(j["n"], "f.json: n"); }),
            "f.json: n: expected an integer");
  EXPECT_EQ(field_error([&] { di::field::text(j["i"], "f.json: i"); }),
            "f.json: i: expected a string");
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
