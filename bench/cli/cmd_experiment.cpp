// Placeholder registrar: replaced by the experiment subcommand's implementation.
#include "bench/cli/commands.hpp"

namespace sidestep::cli {
void register_experiment_commands(CLI::App&, int&) {}
}  // namespace sidestep::cli
