#include "verify/events/event_checks.h"

#include <algorithm>

#include "verify/events/support.h"

namespace drlab::verify {



const std::vector<const CheckRow*>& event_checks() { return per_event_checks(); }

bool is_event_check_name(const std::string& name) {
  if (name == "events") return true;
  return std::any_of(event_checks().begin(), event_checks().end(), [&](const EventCheck* c) { return c->name == name; });
}

std::vector<const EventCheck*> select_event_checks(const std::vector<std::string>& names) {
  std::vector<const EventCheck*> out;
  const auto add = [&](const EventCheck* c) {
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  for (const std::string& n : names) {
    if (n == "events" || n == "all") {
      for (const EventCheck* c : event_checks()) add(c);
      continue;
    }
    for (const EventCheck* c : event_checks()) {
      if (c->name == n) add(c);
    }
  }
  return out;
}

}  // namespace drlab::verify

