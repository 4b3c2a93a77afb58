#include "interrupt.hpp"

#include <atomic>

namespace cganrrt::apps {

namespace {
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_interrupt(int signal) {
  g_interrupted.store(true);
  std::signal(signal, SIG_DFL);  // the second one is not caught
}
}  // namespace

InterruptScope::InterruptScope()
    : previous_int_(std::signal(SIGINT, on_interrupt)),
      previous_term_(std::signal(SIGTERM, on_interrupt)) {}

InterruptScope::~InterruptScope() {
  std::signal(SIGINT, previous_int_ == SIG_ERR ? SIG_DFL : previous_int_);
  std::signal(SIGTERM, previous_term_ == SIG_ERR ? SIG_DFL : previous_term_);
}

bool interrupted() { return g_interrupted.load(); }

}  // namespace cganrrt::apps
