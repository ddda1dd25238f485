// Placeholder registrar: replaced by the track subcommand's implementation.
#include "bench/cli/commands.hpp"

namespace sidestep::cli {
void register_track_command(CLI::App&, int&) {}
}  // namespace sidestep::cli
