#pragma once

namespace cganrrt::apps {

// SIGINT (Ctrl-C) and SIGTERM as a flag that a long command polls: the first signal sets it, and
// the command ends cleanly, keeping what it has done; a second one ends the process at once (the
// signal's default action). catch_interrupts() installs the handlers; interrupted() reads the
// flag from any thread.
void catch_interrupts();
bool interrupted();

// The exit code of a command ended by interrupted(): 128 + SIGINT, as a shell reports Ctrl-C.
inline constexpr int kExitInterrupted = 130;

}  // namespace cganrrt::apps
