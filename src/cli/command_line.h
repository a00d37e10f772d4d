#pragma once

#include <string>
#include <vector>

namespace slipstream::cli {

/// The whole `slipstream` command line: parses `argv` (the program's name first, as `main` has
/// it) into one of the commands and runs it. Every user-input problem is one line on stderr and
/// exit code 2, an internal error exit code 1. `main` is this; a sweep worker runs each race
/// through it too.
int RunCommandLine(std::vector<std::string> argv);

}  // namespace slipstream::cli
