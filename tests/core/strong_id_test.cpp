#include "core/strong_id.h"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

namespace di {
namespace {

using AppleId = StrongId<struct AppleTag>;
using PearId = StrongId<struct PearTag>;

TEST(StrongId, DefaultIsNoneAndIdsCompareByValue) {
  EXPECT_FALSE(AppleId().valid());
  EXPECT_EQ(AppleId(), AppleId::none());
  EXPECT_TRUE(AppleId(0).valid());
  EXPECT_LT(AppleId(2), AppleId(3));
  EXPECT_EQ(AppleId(std::size_t{7}).value(), 7);
  EXPECT_EQ(AppleId(7).index(), std::size_t{7});
}

TEST(StrongId, KindsDoNotMixAndIntsDoNotConvertImplicitly) {
  static_assert(!std::is_convertible_v<AppleId, PearId>);
  static_assert(!std::is_convertible_v<int, AppleId>);
  static_assert(!std::is_convertible_v<AppleId, int>);
  static_assert(sizeof(AppleId) == sizeof(int));
  // An IdVector indexed by apples takes apples, not pears nor ints.
  auto subscript = [](const auto& v, auto id) -> decltype(v[id]) { return v[id]; };
  using Apples = const IdVector<AppleId, int>&;
  static_assert(std::is_invocable_v<decltype(subscript), Apples, AppleId>);
  static_assert(!std::is_invocable_v<decltype(subscript), Apples, PearId>);
  static_assert(!std::is_invocable_v<decltype(subscript), Apples, int>);
}

TEST(IdVector, IndexesByIdAndEnumeratesItsIds) {
  IdVector<AppleId, char> v(3, 'a');
  EXPECT_EQ(v.next_id(), AppleId(3));
  v.push_back('d');
  v[AppleId(1)] = 'b';
  std::string seen;
  int count = 0;
  for (AppleId id : v.ids()) {
    seen += v[id];
    EXPECT_EQ(id.value(), count++);
  }
  EXPECT_EQ(seen, "abad");
  EXPECT_EQ(v.capacity_bytes(), v.capacity() * sizeof(char));
}

}  // namespace
}  // namespace di
