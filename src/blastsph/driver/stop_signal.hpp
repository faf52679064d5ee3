#pragma once
/// \file stop_signal.hpp
/// SIGINT and SIGTERM during a run (docs/deck.md 8, "Interrupted runs"): the
/// handler only records the signal; the run loop finishes the step it is in,
/// writes a checkpoint (docs/checkpoint.md), the state and the records it
/// has, marks summary.json
/// `interrupted` and exits with 128 + the signal number (130, 143), the
/// shell's convention. A second signal while the first is being handled is
/// taken as the same request. The handlers are installed for the lifetime of
/// one StopSignal and the previous ones restored after.
#include <atomic>
#include <csignal>

namespace blastsph {

class StopSignal {
 public:
  StopSignal() {
    received().store(0);
    prev_int_ = std::signal(SIGINT, &StopSignal::on_signal);
    prev_term_ = std::signal(SIGTERM, &StopSignal::on_signal);
  }
  ~StopSignal() {
    std::signal(SIGINT, prev_int_);
    std::signal(SIGTERM, prev_term_);
  }
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// The signal received since construction, 0 if none.
  int pending() const { return received().load(); }
  static const char* name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal"; }

 private:
  static std::atomic<int>& received() {
    static std::atomic<int> s{0};
    return s;
  }
  static void on_signal(int sig) { received().store(sig); }
  using Handler = void (*)(int);
  Handler prev_int_ = SIG_DFL;
  Handler prev_term_ = SIG_DFL;
};

}  // namespace blastsph
