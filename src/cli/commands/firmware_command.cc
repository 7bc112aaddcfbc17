// mexi firmware --pty [--timeout-ms N]: the Action Control firmware on a pseudo terminal, in
// real time, as its own process; prints "pty: <path>" first and serves until killed.

#include <atomic>
#include <csignal>
#include <memory>

#include "cli/commands/command.h"
#include "common/input_error.h"
#include "rig/run_config.h"
#include "hardware/pty_firmware_server.h"
#include "hardware/servo_calibration.h"

namespace mexi::cli {

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

struct FirmwareArgs {
  bool pty = false;
  int timeout_ms = 500;
  std::string servos;
};

int Serve(const FirmwareArgs& a) {
  if (!a.pty) throw InputError("mexi firmware", 0, "only --pty is supported: the firmware serves a pseudo terminal");
  const ServoCalibration calibration =
      ServoCalibration::LoadFile(a.servos.empty() ? DefaultRunConfig().servo_config : a.servos);
  FirmwareOptions options;
  options.watchdog_timeout_s = a.timeout_ms / 1000.0;
  PtyFirmwareServer server(calibration.ToFirmwareConfig(options));
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  server.PrintPath(stdout);
  server.Run(g_stop);
  return kExitOk;
}
}  // namespace

Command AddFirmwareCommand(CLI::App& mexi) {
  auto args = std::make_shared<FirmwareArgs>();
  auto* fw = mexi.add_subcommand("firmware", "run the emulated Action Control firmware on a pseudo terminal");
  fw->add_flag("--pty", args->pty, "serve the Maestro protocol on a new pseudo terminal")->required();
  fw->add_option("--timeout-ms", args->timeout_ms,
                 "serial watchdog: no valid command this long sends servos home (0 = off)")
      ->check(CLI::Range(0, 600000));
  fw->add_option("--servos", args->servos, "servo calibration (default config/servos.yaml)");
  return {fw, [args] { return Serve(*args); }};
}

}  // namespace mexi::cli
