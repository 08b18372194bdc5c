#include "common/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace rot::studies {
namespace {
std::atomic<bool> g_requested{false};
using Handler = void (*)(int);
Handler g_previous = SIG_DFL;

extern "C" void on_sigint(int) {
  g_requested.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process
}
}  // namespace

InterruptScope::InterruptScope() {
  g_requested.store(false);
  g_previous = std::signal(SIGINT, on_sigint);
}

InterruptScope::~InterruptScope() { std::signal(SIGINT, g_previous == SIG_ERR ? SIG_DFL : g_previous); }

bool interrupt_requested() { return g_requested.load(std::memory_order_relaxed); }
void set_interrupt_requested(bool value) { g_requested.store(value); }

}  // namespace rot::studies
