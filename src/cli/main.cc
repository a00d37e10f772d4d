// The `slipstream` command: thin wiring from options to the libraries (cli/command_line.h).
#include <string>
#include <vector>

#include "cli/command_line.h"

int main(int argc, char** argv) {
  return slipstream::cli::RunCommandLine(std::vector<std::string>(argv, argv + argc));
}
