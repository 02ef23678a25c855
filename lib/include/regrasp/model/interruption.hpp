// A request to stop a long decision from outside it — Ctrl-C in Python, where the interpreter
// only notes the signal and acts on it when control returns to it, seconds or minutes late.
// The caller installs a poll for its thread; the decisions' long loops (samples, searched
// ranges, advancement steps) call poll_interrupt() every few hundred units of work, and the poll
// throws to unwind the decision. Without a poll installed, polling costs a thread-local load.
#pragma once

namespace regrasp {

/// A poll: returns to go on, throws (anything) to stop the decision in progress.
using InterruptPoll = void (*)();

/// Installs `poll` for the current thread while it lives (the previous one back after).
class InterruptScope {
 public:
  explicit InterruptScope(InterruptPoll poll);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  InterruptPoll previous_;
};

/// Calls the current thread's poll, if any.
void poll_interrupt();

/// Calls poll_interrupt() on every `every`-th call with the same `counter` (a loop's own count).
inline void poll_interrupt_every(long& counter, long every = 256) {
  if (++counter % every == 0) poll_interrupt();
}

}  // namespace regrasp
