// The mapping of an exception that ends a subcommand to its exit status and message. No input
// provokes an internal error in the executable (that would be a bug to fix), so the mapping is
// tested directly.
#include "cli/exit_status.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

namespace di::cli {
namespace {

template <typename E>
std::exception_ptr thrown(const E& e) {
  return std::make_exception_ptr(e);
}

TEST(ExitStatus, InputErrorIsBadInputWithItsLocation) {
  const ErrorReport r =
      describe_exception(thrown(InputError(SourceLocation{"domain.pddl", 5, 44}, "no such type")));
  EXPECT_EQ(r.exit_status, kExitBadInput);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_EQ(r.what, "no such type");
  EXPECT_EQ(r.where.file, "domain.pddl");
  EXPECT_EQ(r.where.line, 5);
  EXPECT_EQ(r.where.column, 44);

  const ErrorReport usage = describe_exception(thrown(InputError("give --task or --problem")));
  EXPECT_EQ(usage.exit_status, kExitBadInput);
  EXPECT_EQ(usage.what, "give --task or --problem");
  EXPECT_TRUE(usage.where.file.empty());
}

TEST(ExitStatus, OutOfMemoryIsALimit) {
  const ErrorReport r = describe_exception(thrown(std::bad_alloc()));
  EXPECT_EQ(r.exit_status, kExitLimit);
  EXPECT_EQ(r.exit_status, 3);
  EXPECT_EQ(r.what, "memory limit: out of memory");
}

TEST(ExitStatus, AnyOtherExceptionIsAnInternalError) {
  const ErrorReport r = describe_exception(thrown(std::logic_error("index 7 out of range")));
  EXPECT_EQ(r.exit_status, kExitInternalError);
  EXPECT_EQ(r.exit_status, 4);
  EXPECT_EQ(r.what, "internal error (a bug in domain-infer): index 7 out of range");
  EXPECT_TRUE(r.where.file.empty());

  // A std::runtime_error that is not an InputError is a bug too, not bad input.
  EXPECT_EQ(exit_status_for(thrown(std::runtime_error("unexpected"))), kExitInternalError);
  const ErrorReport odd = describe_exception(thrown(42));
  EXPECT_EQ(odd.exit_status, kExitInternalError);
  EXPECT_NE(odd.what.find("internal error (a bug in domain-infer)"), std::string::npos);
}

TEST(ExitStatus, EveryStatusIsDistinct) {
  EXPECT_EQ(exit_status_for(thrown(InputError("bad"))), kExitBadInput);
  EXPECT_EQ(exit_status_for(thrown(std::bad_alloc())), kExitLimit);
  EXPECT_EQ(exit_status_for(thrown(std::logic_error("bug"))), kExitInternalError);
  EXPECT_EQ(exit_status_for(nullptr), kExitInternalError);
  const int statuses[] = {kExitSuccess, kExitNegative, kExitBadInput, kExitLimit,
                          kExitInternalError};
  for (std::size_t i = 0; i < std::size(statuses); ++i)
    for (std::size_t k = i + 1; k < std::size(statuses); ++k)
      EXPECT_NE(statuses[i], statuses[k]);
}

}  // namespace
}  // namespace di::cli
