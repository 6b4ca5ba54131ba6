// Input problems are collected, not thrown one at a time: a reader or validator reports
// every problem it finds (up to a cap) with file and line, and the caller decides.
// The CLI maps a non-empty list to exit status 2 and loads nothing (no half-loaded input).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace drlab {

struct Diagnostic {
  std::string file;
  int line = 0;          // 1-based; 0 when the problem has no single line
  std::string message;
  [[nodiscard]] std::string str() const;  // "file:line: message"
};

class Diagnostics {
 public:
  static constexpr std::size_t kDefaultCap = 50;
  explicit Diagnostics(std::size_t cap = kDefaultCap) : cap_(cap) {}
  void add(std::string file, int line, std::string message);
  [[nodiscard]] bool empty() const { return items_.empty() && dropped_ == 0; }
  [[nodiscard]] bool full() const { return items_.size() >= cap_; }
  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  [[nodiscard]] std::size_t dropped() const { return dropped_; }
  [[nodiscard]] std::string str() const;  // one problem per line, plus "... and N more"
  void append(const Diagnostics& other);

 private:
  std::size_t cap_;
  std::vector<Diagnostic> items_;
  std::size_t dropped_ = 0;
};

// Thrown by the readers when a file cannot be loaded; carries every problem found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics d) : std::runtime_error(d.str()), diagnostics_(std::move(d)) {}
  [[nodiscard]] const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

}  // namespace drlab
