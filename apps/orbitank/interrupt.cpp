#include "interrupt.hpp"

#include <csignal>

namespace orbitank::cli {
namespace {

std::atomic<bool> g_interrupt{false};
std::atomic<int> g_signal{0};

extern "C" void OnSignal(int sig) {
  g_signal.store(sig);
  g_interrupt.store(true);
  std::signal(sig, SIG_DFL);  // the second one ends the process at once
}

}  // namespace

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGXFSZ, SIG_IGN);
}

const std::atomic<bool>& InterruptFlag() { return g_interrupt; }

int InterruptExitCode() {
  const int sig = g_signal.load();
  return sig == 0 ? 0 : 128 + sig;
}

}  // namespace orbitank::cli
