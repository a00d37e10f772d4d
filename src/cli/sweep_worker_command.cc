// `slipstream sweep-worker`: the process a sweep keeps up between races (race/worker_pool.h's
// protocol on stdin and stdout), each race run as its own command line. Not for people: hidden
// from --help; docs/sweep.md says what it is.
#include <fcntl.h>
#include <unistd.h>

#include "cli/command_line.h"
#include "cli/commands.h"
#include "race/worker_pool.h"

namespace slipstream::cli {

Command AddSweepWorkerCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "sweep-worker",
      "run the jobs a sweep writes on stdin (race/worker_pool.h), answering on stdout");
  cmd->group("");
  return {cmd, [] {
            // The answers keep the real stdout; stray writes between jobs go nowhere, so that
            // nothing but an answer reaches the pool.
            const int control = fcntl(1, F_DUPFD_CLOEXEC, 3);
            const int null = open("/dev/null", O_WRONLY);
            if (control < 0 || null < 0) return 1;
            dup2(null, 1);
            close(null);
            return ServeWorkerJobs(0, control, [](const std::vector<std::string>& args) {
              std::vector<std::string> argv = {"slipstream"};
              argv.insert(argv.end(), args.begin(), args.end());
              return RunCommandLine(argv);
            });
          }};
}

}  // namespace slipstream::cli
