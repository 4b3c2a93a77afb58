#pragma once

#include <csignal>

namespace cganrrt::apps {

// SIGINT (Ctrl-C) and SIGTERM as a flag that a long step of a command polls, for as long as an
// InterruptScope lives: the first signal sets the flag, and the step ends cleanly, keeping what
// it has done; a second one ends the process at once (the signal's default action). Outside a
// scope the signals act as usual, so a command that is not polling cannot be held up by one.
// interrupted() reads the flag from any thread.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  using Handler = void (*)(int);
  Handler previous_int_;
  Handler previous_term_;
};
bool interrupted();

// The exit code of a command ended by interrupted(): 128 + SIGINT, as a shell reports Ctrl-C.
inline constexpr int kExitInterrupted = 130;

}  // namespace cganrrt::apps
