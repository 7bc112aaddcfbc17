#include "run/stop_signals.h"

#include <signal.h>

namespace mexi {

namespace {
volatile sig_atomic_t g_received = 0;
struct sigaction g_previous_int, g_previous_term;

void OnStopSignal(int signo) {
  g_received = signo;
  // the next one is not caught: a run that does not stop can still be killed
  signal(signo, SIG_DFL);
}
}  // namespace

StopSignals::StopSignals() {
  g_received = 0;
  struct sigaction action {};
  action.sa_handler = &OnStopSignal;
  action.sa_flags = SA_RESTART;  // a signal must not fail a write or a serial read
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

int StopSignals::received() { return g_received; }

const char* StopSignals::received_name() {
  switch (g_received) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "";
  }
}

}  // namespace mexi
