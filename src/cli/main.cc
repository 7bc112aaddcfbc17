// mexi: the command line of the MEXI twin. One subcommand per file in src/cli/commands/.
// Exit codes: 0 everything held, 1 an expectation failed, 2 bad input.

#include <spdlog/spdlog.h>

#include <cstdio>
#include <opencv2/core/utils/logger.hpp>
#include <string>

#include "cli/commands/command.h"
#include "loop/startup_timer.h"
#include "common/input_error.h"
#include "common/whole_file.h"

namespace {

// one line per error: CLI11's own message and where help is, instead of its two lines
std::string OneLineFailure(const CLI::App* app, const CLI::Error& e) {
  return "error: " + std::string(e.what()) + " (mexi " + (app->get_parent() ? app->get_name() + " " : "") + "--help)\n";
}

// `mexi frobnicate`: names the word and the subcommands (CLI11 only says an argument was not
// expected); an option first (--help) is CLI11's to answer
bool IsUnknownSubcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->check_name(word)) return false;
  }
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
  std::fprintf(stderr, "error: unknown subcommand '%s' (the subcommands: %s; mexi --help)\n", word.c_str(),
               names.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  mexi::MarkMainEntry();  // start-up is measured from the process's start (loop/startup_timer.h)
  // OpenCV's own warnings (a video backend probing, a codec) would add lines to the one error
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  CLI::App app{"MEXI twin: a physics-simulated digital twin of the MEXI robot head"};
  app.require_subcommand(1);
  app.failure_message(OneLineFailure);
  spdlog::set_pattern("%^%l%$: %v");
  using namespace mexi::cli;
  const std::vector<Command> commands = {AddRunCommand(app),      AddFirmwareCommand(app),       AddBatchCommand(app),
                                         AddPerceiveCommand(app), AddEvalPerceptionCommand(app), AddBenchCommand(app),
                                         AddLiveCommand(app),     AddGalleryCommand(app)};

  if (IsUnknownSubcommand(app, argc, argv)) return kExitBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const mexi::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const mexi::WriteError& e) {
    // an output could not be written (a full disk): nothing half-written is left
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitIncomplete;
  } catch (const std::exception& e) {
    // not the input's fault (a device, the GL context): report it, never crash
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailed;
  }
  return kExitOk;
}
