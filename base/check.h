// Always-on internal checks. A failed check is a bug in fragcheck, never a user error: it
// throws InternalError (caught at the CLI and runner boundaries and reported with its place),
// and it does not vanish in release builds the way assert() does.
#pragma once

#include <stdexcept>
#include <string>

namespace fragcheck {

struct InternalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void internal_error(const char* file, int line, const std::string& what);

}  // namespace fragcheck

#define FC_CHECK(cond)                                                          \
  do {                                                                          \
    if (!(cond)) ::fragcheck::internal_error(__FILE__, __LINE__, "check failed: " #cond); \
  } while (0)
#define FC_CHECK_MSG(cond, msg)                                                 \
  do {                                                                          \
    if (!(cond)) ::fragcheck::internal_error(__FILE__, __LINE__, (msg));        \
  } while (0)
#define FC_CHECK_FAIL(msg) ::fragcheck::internal_error(__FILE__, __LINE__, (msg))
