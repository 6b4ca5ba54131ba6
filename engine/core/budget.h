// The time budget of a command as a value: a deadline on the steady clock that every phase
// (reading, validating, meshing, writing) can consult, so that --time-limit bounds the
// whole command and not only the refinement loop (README, "The contract").
//
// A phase that cannot return a partial result (validation: a PSLG validated up to some
// pair of segments is not a validated PSLG) throws TimeBudgetExceeded naming the phase;
// `drlab mesh` turns that into a run.json with status budget-exhausted and no mesh. The
// refinement loop keeps its own check (engine/refine/refiner.h) and is handed the time
// that is left.
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>

namespace drlab {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  // No deadline.
  Deadline() = default;
  Deadline(Clock::time_point start, double seconds)
      : start_(start), at_(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))),
        seconds_(seconds), set_(true) {}

  [[nodiscard]] bool set() const { return set_; }
  [[nodiscard]] bool expired() const { return set_ && Clock::now() >= at_; }
  // Seconds left (0 when expired; a large value when there is no deadline).
  [[nodiscard]] double remaining_s() const {
    if (!set_) return 1e300;
    const double left = std::chrono::duration<double>(at_ - Clock::now()).count();
    return left > 0 ? left : 0;
  }
  [[nodiscard]] double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  [[nodiscard]] double seconds() const { return seconds_; }

 private:
  Clock::time_point start_{};
  Clock::time_point at_{};
  double seconds_ = 0;
  bool set_ = false;
};

// The deadline passed during `phase` ("validate", ...), which could not finish.
class TimeBudgetExceeded : public std::runtime_error {
 public:
  TimeBudgetExceeded(std::string phase, double elapsed_s)
      : std::runtime_error("the time limit was reached while the " + phase + " phase ran (after " +
                           std::to_string(elapsed_s) + " s)"),
        phase_(std::move(phase)), elapsed_s_(elapsed_s) {}
  [[nodiscard]] const std::string& phase() const { return phase_; }
  [[nodiscard]] double elapsed_s() const { return elapsed_s_; }

 private:
  std::string phase_;
  double elapsed_s_;
};

}  // namespace drlab
