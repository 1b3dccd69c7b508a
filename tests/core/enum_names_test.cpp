#include "core/enum_names.h"

#include <gtest/gtest.h>

namespace di {
namespace {

enum class Colour { kRed, kGreen, kBlue, kUnnamed };

constexpr EnumName<Colour> kColourNames[] = {
    {Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "light blue"}};

TEST(EnumNames, EveryNameAndValueGoThereAndBack) {
  for (const EnumName<Colour>& row : kColourNames) {
    EXPECT_EQ(enum_name<Colour>(kColourNames, row.value), row.name);
    EXPECT_EQ(parse_enum<Colour>(kColourNames, row.name, "colour"), row.value);
  }
  EXPECT_EQ(enum_names<Colour>(kColourNames),
            (std::vector<std::string>{"red", "green", "light blue"}));
}

TEST(EnumNames, AValueWithoutARowIsAQuestionMark) {
  EXPECT_EQ(enum_name<Colour>(kColourNames, Colour::kUnnamed), "?");
}

TEST(EnumNames, AnUnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    parse_enum<Colour>(kColourNames, "Red", "colour");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'Red' (expected red, green or light blue)");
  }
  EXPECT_THROW(parse_enum<Colour>(kColourNames, "", "colour"), InputError);
}

TEST(EnumNames, ChoicesTextJoinsWithCommasAndOr) {
  EXPECT_EQ(choices_text({}), "");
  EXPECT_EQ(choices_text({"a"}), "a");
  EXPECT_EQ(choices_text({"a", "b"}), "a or b");
  EXPECT_EQ(choices_text({"a", "b", "c"}), "a, b or c");
}

}  // namespace
}  // namespace di
