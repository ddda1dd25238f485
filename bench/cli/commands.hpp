#pragma once
/// Each subcommand of `sidestep` registers itself on the app; its callback returns the
/// process exit code through the shared `exit_code` (0 ok, 2 bad input, 3 gate failed, 4 I/O error).
#include <CLI/CLI.hpp>

namespace sidestep::cli {

void register_run_command(CLI::App& app, int& exit_code);
void register_track_command(CLI::App& app, int& exit_code);
void register_experiment_commands(CLI::App& app, int& exit_code);  // experiment, merge, reproduce
void register_params_commands(CLI::App& app, int& exit_code);      // params, schema

}  // namespace sidestep::cli
