// tumble: DEM simulation and analysis of beads in rotary drums.
#include "app/Command.hpp"
#include "scenes/InputError.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"Tumble: DEM of bead mixing and segregation in rotary drums (version " TUMBLE_VERSION ")"};
  app.require_subcommand(1);
  app.set_version_flag("--version", TUMBLE_VERSION);
  int status = 0;
  for (auto& setup : tumble::cli::commands()) setup(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tumble::InputError& e) {
    std::fprintf(stderr, "tumble: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumble: error: %s\n", e.what());
    return 1;
  }
  return status;
}
