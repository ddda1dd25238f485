// Placeholder registrar: replaced by the run subcommand's implementation.
#include "bench/cli/commands.hpp"

namespace sidestep::cli {
void register_run_command(CLI::App&, int&) {}
}  // namespace sidestep::cli
