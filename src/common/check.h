#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

/// An invariant that must hold whatever the input (Drake's DRAKE_DEMAND): checked in every build,
/// it prints "FILE:LINE: invariant violated: CONDITION: MESSAGE" to stderr and aborts. For bugs,
/// not for bad user input (that is an InputError, common/input_error.h). The message is a fmt
/// format string with its arguments, evaluated only when the check fails.
#define SLIPSTREAM_DEMAND(condition, ...)                                       \
  do {                                                                          \
    if (!(condition)) [[unlikely]] {                                            \
      ::slipstream::internal::DemandFailed(#condition, __FILE__, __LINE__,      \
                                           ::fmt::format(__VA_ARGS__).c_str()); \
    }                                                                           \
  } while (false)

namespace slipstream::internal {

[[noreturn]] inline void DemandFailed(const char* condition, const char* file, int line,
                                      const char* message) {
  std::fprintf(stderr, "%s:%d: invariant violated: %s: %s\n", file, line, condition, message);
  std::abort();
}

}  // namespace slipstream::internal
