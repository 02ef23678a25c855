#include "regrasp/model/interruption.hpp"

namespace regrasp {

namespace {
thread_local InterruptPoll current_poll = nullptr;
}  // namespace

InterruptScope::InterruptScope(InterruptPoll poll) : previous_(current_poll) { current_poll = poll; }

InterruptScope::~InterruptScope() { current_poll = previous_; }

void poll_interrupt() {
  if (current_poll != nullptr) current_poll();
}

}  // namespace regrasp
