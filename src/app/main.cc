// mexi: the command line of the MEXI twin. One subcommand per file in src/app/commands/.
// Exit codes: 0 everything held, 1 an expectation failed, 2 bad input.

#include <spdlog/spdlog.h>

#include <cstdio>

#include "app/commands/command.h"
#include "common/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"MEXI twin: a physics-simulated digital twin of the MEXI robot head"};
  app.require_subcommand(1);
  spdlog::set_pattern("%^%l%$: %v");
  using namespace mexi::cli;
  const std::vector<Command> commands = {AddRunCommand(app),      AddFirmwareCommand(app),       AddBatchCommand(app),
                                         AddPerceiveCommand(app), AddEvalPerceptionCommand(app), AddBenchCommand(app),
                                         AddLiveCommand(app),     AddGalleryCommand(app)};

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
  } catch (const std::exception& e) {
    // not the input's fault (a device, the GL context): report it, never crash
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailed;
  }
  return kExitOk;
}
