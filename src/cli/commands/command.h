#pragma once
// The subcommands of `mexi`, one file each (src/cli/commands/<name>_command.cc). Each adds its
// CLI11 subcommand and returns what to run when it was chosen; main() owns parsing and turns
// InputError into exit code 2.

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace mexi::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;      // an expectation (or a target) did not hold
inline constexpr int kExitBadInput = 2;    // the message names the file, the line and what is wrong
inline constexpr int kExitIncomplete = 3;  // the run could not be completed: an output could not be written

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command AddRunCommand(CLI::App& mexi);
Command AddFirmwareCommand(CLI::App& mexi);
Command AddPerceiveCommand(CLI::App& mexi);
Command AddEvalPerceptionCommand(CLI::App& mexi);
Command AddBatchCommand(CLI::App& mexi);
Command AddBenchCommand(CLI::App& mexi);
Command AddLiveCommand(CLI::App& mexi);
Command AddGalleryCommand(CLI::App& mexi);

}  // namespace mexi::cli
