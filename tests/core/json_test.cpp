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

// The InputError parse_json throws for `text`; fails the test when it throws none.
di::InputError parse_error(const std::string& text) {
  try {
    di::parse_json(text, "t.json");
  } catch (const di::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for " << text;
  return di::InputError("none");
}

TEST(Json, NumberOutOfRangeIsAnInputErrorAtItsLineAndColumn) {
  // The library's own tag ("[json.exception.out_of_range.406]") never reaches the user.
  for (const char* number : {"1e999", "-1e999", "1e400"}) {
    const di::InputError e = parse_error(std::string("{\n  \"a\": 1,\n  \"x\": ") + number + "\n}");
    EXPECT_EQ(e.where().file, "t.json");
    EXPECT_EQ(e.where().line, 3) << e.what();
    EXPECT_GE(e.where().column, 8) << e.what();
    EXPECT_NE(e.detail().find("number overflow"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  }
}

TEST(Json, SyntaxErrorsCarryTheirLineAndColumn) {
  const di::InputError e = parse_error("{\n  \"a\": 1,\n  \"b\": tru\n}");
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_GE(e.where().column, 8) << e.what();
  EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find("parse error at line"), std::string::npos) << e.what();
  const di::InputError end = parse_error("{\"a\": [1, 2");
  EXPECT_EQ(end.where().line, 1) << end.what();
}

TEST(Json, DuplicateKeysAreRefusedWithBothLocationsAtAnyDepth) {
  const di::InputError top = parse_error("{\"a\": 1,\n \"a\": 2}");
  EXPECT_EQ(top.where().line, 2) << top.what();
  EXPECT_NE(top.detail().find("duplicate key \"a\""), std::string::npos) << top.what();
  EXPECT_NE(top.detail().find("line 1"), std::string::npos) << top.what();
  const di::InputError deep =
      parse_error("{\"x\": [{\"b\": 1}, {\"c\": {\"d\": 1,\n\n \"d\": [1]}}]}");
  EXPECT_EQ(deep.where().line, 3) << deep.what();
  EXPECT_NE(deep.detail().find("\"d\""), std::string::npos) << deep.what();
  // The same key in different objects, and keys that differ only in case, are fine.
  const di::Json ok = di::parse_json(R"({"a": {"k": 1}, "b": {"k": 2}, "K": 3, "k": 4})", "ok");
  EXPECT_EQ(ok["b"]["k"], 2);
  EXPECT_EQ(ok["K"], 3);
}

TEST(Json, FieldErrorsKeepTheFileTheFieldAndTheMessageApart) {
  const di::Json j = di::parse_json(R"({"bodies": [{"name": 3}]})", "s.json");
  try {
    di::JsonField(j, "s.json")["bodies"].elements()[0]["name"].text();
    FAIL();
  } catch (const di::InputError& e) {
    EXPECT_EQ(e.where().file, "s.json");
    EXPECT_EQ(e.field(), "bodies[0].name");
    EXPECT_EQ(e.message(), "expected a string, got 3");
    EXPECT_EQ(std::string(e.what()), "s.json: bodies[0].name: expected a string, got 3");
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
            "f.json: expected an object");
  EXPECT_EQ(field_error([&] { di::field::number(j["s"], "f.json: s"); }),
            "f.json: s: expected a number, got \"x\"");
  EXPECT_EQ(field_error([&] { di::field::number(j["nan"], "f.json: nan"); }),
            "f.json: nan: not a finite number");
  EXPECT_EQ(field_error([&] { di::field::integer(j["n"], "f.json: n"); }),
            "f.json: n: expected an integer from -2147483648 to 2147483647, got 1.5");
  EXPECT_EQ(field_error([&] { di::field::text(j["i"], "f.json: i"); }),
            "f.json: i: expected a string, got 3");
}

// Integers are range-checked, never truncated or wrapped (4294967324 was read as 28).
TEST(Json, IntegersOutOfRangeNameTheFieldAndTheRange) {
  const di::Json j = di::parse_json(
      R"({"big": 4294967324, "bigger": 99999999999, "huge": 18446744073709551616,
          "neg": -1, "exp": 1e3, "frac": 2.5, "ok": 28, "s": "7"})",
      "f.json");
  const di::JsonField root(j, "f.json");
  EXPECT_EQ(field_error([&] { (void)root["big"].integer<int>(); }),
            "f.json: big: expected an integer from -2147483648 to 2147483647, got 4294967324");
  EXPECT_EQ(field_error([&] { (void)root["bigger"].integer(0, 28); }),
            "f.json: bigger: expected an integer from 0 to 28, got 99999999999");
  EXPECT_NE(field_error([&] { (void)root["huge"].integer<std::int64_t>(); }).find("f.json: huge:"),
            std::string::npos);
  EXPECT_EQ(field_error([&] { (void)root["neg"].unsigned_integer(); }),
            "f.json: neg: expected an integer from 0 to 18446744073709551615, got -1");
  EXPECT_NE(field_error([&] { (void)root["exp"].integer(0, 5000); }), "");
  EXPECT_NE(field_error([&] { (void)root["frac"].integer(0, 5); }), "");
  EXPECT_EQ(field_error([&] { (void)root["s"].integer(0, 5); }),
            "f.json: s: expected an integer, got \"7\"");
  EXPECT_EQ(root["ok"].integer(0, 28), 28);
  EXPECT_EQ(root["big"].integer<std::int64_t>(), 4294967324);
  EXPECT_EQ(root["bigger"].unsigned_integer(), 99999999999u);
}

TEST(Json, JsonFieldNamesTheFileAndThePathOfEveryFailure) {
  const di::Json j = di::parse_json(
      R"({"format": "domain-infer/thing@1", "a": {"b": [1, "x", true, null]}, "t": true,
          "s": ""})",
      "f.json");
  const di::JsonField root(j, "f.json");
  EXPECT_NO_THROW(root.check_format("thing", 1));
  EXPECT_EQ(field_error([&] { root.check_format("thing", 2); }),
            "f.json: format is \"domain-infer/thing@1\", expected \"domain-infer/thing@2\"");
  const std::vector<di::JsonField> b = root["a"]["b"].elements();
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[1].path(), "a.b[1]");
  EXPECT_EQ(b[0].number(), 1.0);
  EXPECT_EQ(field_error([&] { (void)b[1].number(); }),
            "f.json: a.b[1]: expected a number, got \"x\"");
  EXPECT_EQ(b[2].boolean(), true);
  EXPECT_EQ(field_error([&] { (void)b[0].boolean(); }),
            "f.json: a.b[0]: expected true or false, got 1");
  EXPECT_EQ(field_error([&] { (void)root["a"]["c"]; }), "f.json: a: missing field 'c'");
  EXPECT_EQ(field_error([&] { (void)root["t"]["c"]; }), "f.json: t: expected an object");
  EXPECT_EQ(field_error([&] { (void)root["a"]["b"].elements(5, 5); }),
            "f.json: a.b: expected an array of 5 element(s), got 4");
  EXPECT_EQ(field_error([&] { (void)root["a"].elements(); }), "f.json: a: expected an array");
  EXPECT_EQ(field_error([&] { (void)root["s"].name(); }), "f.json: s: expected a non-empty string");
  EXPECT_EQ(field_error([&] { (void)b[0].number_in(2, 3); }),
            "f.json: a.b[0]: expected a number from 2 to 3, got 1");
  EXPECT_FALSE(root["a"].optional("b")->elements().empty());
  EXPECT_FALSE(root["a"].optional("c").has_value());
  EXPECT_FALSE(root.has("nothing"));
  // The error carries the file apart from the rest (the CLI's JSON error object reads it).
  try {
    (void)b[3].text();
    FAIL();
  } catch (const di::InputError& e) {
    EXPECT_EQ(e.where().file, "f.json");
    EXPECT_EQ(e.detail(), "a.b[3]: expected a string, got null");
  }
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
