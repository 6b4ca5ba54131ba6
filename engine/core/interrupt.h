// A request to stop, as a value every phase can poll: `drlab mesh` installs handlers for
// SIGINT and SIGTERM that only record the signal here (an atomic store, async-signal-safe),
// and the refinement loop (engine/refine/refiner.h) ends its run with status `interrupted`
// at the next step that sees it, so that the command can still write the mesh so far and a
// run.json saying so (README, "The contract": exit 130). Nothing else in the engine reads
// it, and a process that installs no handler never sets it: engine behaviour is unchanged.
#pragma once

#include <atomic>
#include <csignal>

namespace drlab {

namespace detail {
inline std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free store");
}  // namespace detail

// The signal that asked the process to stop, 0 when none did.
inline int interrupt_signal() noexcept { return detail::g_interrupt_signal.load(std::memory_order_relaxed); }
inline bool interrupt_requested() noexcept { return interrupt_signal() != 0; }
// Records `sig` (the first one wins); safe inside a signal handler.
inline void request_interrupt(int sig) noexcept {
  int none = 0;
  detail::g_interrupt_signal.compare_exchange_strong(none, sig, std::memory_order_relaxed);
}

namespace detail {
inline void on_interrupt(int sig) { request_interrupt(sig); }
}  // namespace detail

// SIGINT and SIGTERM record themselves and then return to their default action (SA_RESETHAND):
// the first asks for a clean stop, a second one ends the process at once.
inline void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = &detail::on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// In a child process that stops when asked (the cgal peer): where the handlers above are
// installed, they stay installed however often the signal comes. A Ctrl-C reaches the child
// from the terminal and again from its parent, which forwards the request; neither may kill it
// before it has sent the mesh so far.
inline void keep_interrupt_handlers() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (old.sa_handler != &detail::on_interrupt) continue;
    struct sigaction sa {};
    sa.sa_handler = &detail::on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(sig, &sa, nullptr);
  }
}

}  // namespace drlab
