#include "cli/exit_status.h"

#include <new>

namespace di::cli {

namespace {

ErrorReport internal_error(const std::string& what) {
  return {kExitInternalError, "internal error (a bug in domain-infer): " + what, {}};
}

}  // namespace

ErrorReport describe_exception(std::exception_ptr e) {
  if (!e)
    return internal_error("an error without an exception");
  try {
    std::rethrow_exception(e);
  } catch (const InputError& error) {
    if (error.where().file.empty())
      return {kExitBadInput, error.what(), {}};
    return {kExitBadInput, error.detail(), error.where()};
  } catch (const std::bad_alloc&) {
    return {kExitLimit, "out of memory", {}};
  } catch (const std::exception& error) {
    return internal_error(error.what());
  } catch (...) {
    return internal_error("an exception that is not a std::exception");
  }
}

int exit_status_for(std::exception_ptr e) {
  return describe_exception(e).exit_status;
}

}  // namespace di::cli
