#include "core/names.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "core/error.h"
#include "core/json.h"

namespace {

TEST(Names, PddlNamesAreALetterThenLettersDigitsDashesAndUnderscores) {
  for (const char* ok : {"b0", "zone-red", "peg_1", "B0", "x"})
    EXPECT_TRUE(di::is_pddl_name(ok)) << ok;
  for (const std::string& bad :
       {std::string(""), std::string("0b"), std::string("-x"), std::string("_x"),
        std::string("b 0"), std::string("b(0"), std::string("b)"), std::string("a;b"),
        std::string("?x"), std::string(":init"), std::string("a\tb"), std::string("a\nb"),
        std::string("a\x01"), std::string("a\0b", 3), std::string("caf\xc3\xa9")})
    EXPECT_FALSE(di::is_pddl_name(bad)) << bad;
}

// Whatever the text, a name that passes is one token of PDDL that reads back as itself (folded).
RC_GTEST_PROP(Names, AnAcceptedNameHasNoCharacterPddlTreatsSpecially, (const std::string& name)) {
  if (!di::is_pddl_name(name))
    return;
  for (const char c : name) {
    RC_ASSERT(c != ' ' && c != '(' && c != ')' && c != ';' && c != '?' && c != ':');
    RC_ASSERT(static_cast<unsigned char>(c) > 0x20 && static_cast<unsigned char>(c) < 0x7f);
  }
  RC_ASSERT(di::is_pddl_name(di::pddl_folded(name)));
}

TEST(Names, AScopeRefusesANameTwiceWithoutRegardToCaseNamingBothFields) {
  di::NameScope scope("object");
  scope.declare("b0", "p.json", "objects[0].name");
  scope.declare("b1", "p.json", "objects[1].name");
  try {
    scope.declare("B0", "p.json", "objects[2].name");
    FAIL();
  } catch (const di::InputError& e) {
    EXPECT_EQ(e.where().file, "p.json");
    EXPECT_EQ(e.field(), "objects[2].name");
    EXPECT_NE(e.message().find("objects[0].name"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(scope.contains("B1"));
  EXPECT_THROW(scope.declare("b 2", "p.json", "objects[3].name"), di::InputError);
}

TEST(Names, JsonFieldsReadDeclaredNames) {
  const di::Json j = di::parse_json(R"({"o": [{"name": "a"}, {"name": "x;y"}]})", "f.json");
  const auto objects = di::JsonField(j, "f.json")["o"].elements();
  di::NameScope scope("object");
  EXPECT_EQ(objects[0]["name"].declared_name(scope), "a");
  try {
    objects[1]["name"].declared_name(scope);
    FAIL();
  } catch (const di::InputError& e) {
    EXPECT_EQ(e.field(), "o[1].name");
    EXPECT_NE(e.message().find("not a PDDL name"), std::string::npos) << e.what();
  }
}

}  // namespace
