#include "cli/exit_status.h"

#include <new>

namespace di::cli {

namespace {

ErrorReport internal_error(const std::string& what) {
  const std::string text = "internal error (a bug in domain-infer): " + what;
  return {kExitInternalError, text, {}, {}, text};
}

}  // namespace

ErrorReport describe_exception(std::exception_ptr e) {
  if (!e)
    return internal_error("an error without an exception");
  try {
    std::rethrow_exception(e);
  } catch (const InputError& error) {
    if (error.where().file.empty())
      return {kExitBadInput, error.what(), {}, error.field(), error.message()};
    return {kExitBadInput, error.detail(), error.where(), error.field(), error.message()};
  } catch (const LimitError& error) {
    if (error.where().file.empty())
      return {kExitLimit, error.what(), {}, {}, error.message()};
    return {kExitLimit, error.message(), error.where(), {}, error.message()};
  } catch (const std::bad_alloc&) {
    return {kExitLimit, "memory limit: out of memory", {}, {}, "memory limit: out of memory"};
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
