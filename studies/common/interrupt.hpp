// Ctrl-C for long studies: while an InterruptScope is alive, the first SIGINT only sets a
// flag that the study polls (interrupt_requested()) to stop cleanly and write what it has
// finished; a second SIGINT kills the process as usual. The previous handler is restored
// when the scope ends.
#pragma once

namespace rot::studies {

class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

bool interrupt_requested();
// For tests: behave as if Ctrl-C had been pressed (or clear the flag).
void set_interrupt_requested(bool value);

}  // namespace rot::studies
