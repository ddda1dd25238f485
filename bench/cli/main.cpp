// build/sidestep: the command-line front end. Subcommands live in cmd_*.cpp.
#include <cstdio>
#include <exception>
#include <iostream>

#include "bench/cli/commands.hpp"
#include "core/input_error.hpp"
#include "core/output_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sidestep: a seeded, lockstep 2D simulator and benchmark harness for dynamic "
               "obstacle avoidance with a 2D lidar"};
  app.set_version_flag("--version", std::string("sidestep ") + SIDESTEP_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  sidestep::cli::register_run_command(app, exit_code);
  sidestep::cli::register_track_command(app, exit_code);
  sidestep::cli::register_experiment_commands(app, exit_code);
  sidestep::cli::register_params_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const sidestep::InputError& e) {
    std::cerr << "sidestep: error: " << e.what() << "\n";
    return 2;
  } catch (const sidestep::OutputError& e) {
    std::cerr << "sidestep: I/O error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "sidestep: internal error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
