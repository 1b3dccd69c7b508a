// The exit statuses of every domain-infer subcommand, and the one mapping of an exception that
// ends a subcommand to its status and message. Apart from command.h so that a test can compile it
// alone (it needs only core).
//
//   0  success (solved, valid)
//   1  a negative answer (proven unsolvable, an invalid plan, a search that found no domain)
//   2  bad input or usage (di::InputError: a malformed file, a wrong flag; a failed write)
//   3  a limit hit (a time, memory, expansion, test or query limit; also running out of memory)
//   4  an internal error: any other exception, which is a bug in domain-infer, never the input's
#pragma once

#include <exception>
#include <string>

#include "core/error.h"

namespace di::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitNegative = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitLimit = 3;
inline constexpr int kExitInternalError = 4;

// What an exception means to the user: the exit status, the message without its location, and the
// location (empty when unknown); for a field of a structured file also the field's path and the
// message without it (what = "<field>: <message>").
struct ErrorReport {
  int exit_status = kExitInternalError;
  std::string what;
  SourceLocation where;
  std::string field;
  std::string message;
};

// di::InputError: 2, its message, field and location. di::LimitError: 3, the same. std::bad_alloc:
// 3, "memory limit: out of memory". Anything else (a std::exception or not): 4, "internal error (a
// bug in domain-infer): <what()>".
ErrorReport describe_exception(std::exception_ptr e);
int exit_status_for(std::exception_ptr e);

}  // namespace di::cli
