#pragma once
// Subcommands register themselves here: one file per subcommand, no central edit.
// A subcommand's setup adds itself to the CLI11 app and sets the callback that runs it.
// The callback returns the exit status (0 ok, 1 run-time failure, 2 bad input).
#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace tumble::cli {

using CommandSetup = std::function<void(CLI::App& app, int& exit_status)>;

inline std::vector<CommandSetup>& commands() {
  static std::vector<CommandSetup> list;
  return list;
}

struct RegisterCommand {
  explicit RegisterCommand(CommandSetup setup) { commands().push_back(std::move(setup)); }
};

}  // namespace tumble::cli
