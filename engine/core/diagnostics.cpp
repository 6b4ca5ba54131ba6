#include "engine/core/diagnostics.h"

namespace drlab {

std::string Diagnostic::str() const {
  // Appended piece by piece: `":" + std::to_string(line)` trips GCC 12's -Wrestrict
  // false positive (a known libstdc++ issue).
  std::string s = file;
  if (line > 0) {
    s.push_back(':');
    s.append(std::to_string(line));
  }
  s.append(": ");
  s.append(message);
  return s;
}

void Diagnostics::add(std::string file, int line, std::string message) {
  if (items_.size() >= cap_) {
    ++dropped_;
    return;
  }
  items_.push_back({std::move(file), line, std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items_) add(d.file, d.line, d.message);
  dropped_ += other.dropped_;
}

std::string Diagnostics::str() const {
  std::string s;
  for (const auto& d : items_) {
    if (!s.empty()) s += '\n';
    s += d.str();
  }
  if (dropped_ > 0) s += "\n... and " + std::to_string(dropped_) + " more problems";
  return s;
}

}  // namespace drlab
