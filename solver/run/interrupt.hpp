#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run: while a StopOnSignal is alive, either signal asks
// the run to stop at the end of the current step (it then writes a final checkpoint and
// particle file). The handler is one-shot: a second Ctrl-C kills the program at once.
namespace sphst {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers
  ~StopOnSignal();  // restores the previous ones
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  int signal() const;  // the signal received (SIGINT or SIGTERM), or 0
};

// "SIGINT", "SIGTERM", or "signal" for any other.
const char* signal_name(int signal);

}  // namespace sphst
