#include "generators/params.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace drlab::generators {

void refuse(const std::string& family, const std::string& message) {
  throw ParameterError(family + ": " + message);
}

std::string shortest(double v) {
  if (v == 0.0) return "0";  // also for -0.0: no sign in headers
  char buf[64];
  // Shortest round-trip digits in %g style ("1000", "0.001", "1e-07"), independent of locale.
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, r.ptr);
}

namespace {

std::string bound_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return shortest(v);
}

std::string interval_text(const ParamSpec& s) {
  return std::string(s.lo_open || std::isinf(s.lo) ? "(" : "[") + bound_text(s.lo) + ", " + bound_text(s.hi) +
         (s.hi_open || std::isinf(s.hi) ? ")" : "]");
}

bool in_range(const ParamSpec& s, double v) {
  if (s.lo_open ? !(v > s.lo) : !(v >= s.lo)) return false;
  if (s.hi_open ? !(v < s.hi) : !(v <= s.hi)) return false;
  return true;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

// std::from_chars is locale-independent and correctly rounded, so "0.7" is the same double
// on every machine.
bool parse_double(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;  // from_chars does not accept a leading '+'
  const auto r = std::from_chars(first, t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(out);
}

bool parse_int(const std::string& text, std::int64_t& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;
  const auto r = std::from_chars(first, t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool parse_bool(const std::string& text, bool& out) {
  const std::string t = trim(text);
  if (t == "true" || t == "on" || t == "yes" || t == "1") return out = true, true;
  if (t == "false" || t == "off" || t == "no" || t == "0") return out = false, true;
  return false;
}

ParamValue parse_value(const std::string& family, const ParamSpec& s, const std::string& text) {
  const std::string where = s.name + "=" + text + ": ";
  ParamValue v;
  v.type = s.type;
  if (s.auto_allowed && trim(text) == "auto") {
    v.is_auto = true;
    v.text = "auto";
    return v;
  }
  switch (s.type) {
    case ParamType::Real: {
      if (!parse_double(text, v.real)) refuse(family, where + "not a finite number");
      if (!in_range(s, v.real)) refuse(family, where + "out of range, must be in " + interval_text(s));
      v.text = shortest(v.real);
      break;
    }
    case ParamType::Integer: {
      if (!parse_int(text, v.integer)) refuse(family, where + "not an integer");
      if (!in_range(s, static_cast<double>(v.integer)))
        refuse(family, where + "out of range, must be an integer in " + interval_text(s));
      if (s.even && v.integer % 2 != 0) refuse(family, where + "must be even");
      v.text = std::to_string(v.integer);
      break;
    }
    case ParamType::Boolean: {
      if (!parse_bool(text, v.boolean)) refuse(family, where + "not a boolean (true/false, on/off, yes/no, 1/0)");
      v.text = v.boolean ? "true" : "false";
      break;
    }
    case ParamType::RealList: {
      const std::string t = trim(text);
      if (!t.empty()) {
        std::size_t start = 0;
        for (;;) {
          const std::size_t comma = t.find(',', start);
          const std::string item = t.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
          double x = 0;
          if (!parse_double(item, x))
            refuse(family, where + "item " + std::to_string(v.list.size() + 1) + " ('" + trim(item) +
                               "') is not a finite number");
          if (!in_range(s, x))
            refuse(family, where + "item " + std::to_string(v.list.size() + 1) + " = " + shortest(x) +
                               " out of range, each value must be in " + interval_text(s));
          v.list.push_back(x);
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
      }
      if (v.list.size() < s.min_count || v.list.size() > s.max_count) {
        std::string want = s.min_count == s.max_count ? std::to_string(s.min_count)
                           : s.max_count == std::numeric_limits<std::size_t>::max()
                               ? "at least " + std::to_string(s.min_count)
                               : "between " + std::to_string(s.min_count) + " and " + std::to_string(s.max_count);
        refuse(family, where + "has " + std::to_string(v.list.size()) + " values, expected " + want +
                           " comma-separated values");
      }
      for (std::size_t i = 0; i < v.list.size(); ++i) v.text += (i ? "," : "") + shortest(v.list[i]);
      break;
    }
  }
  return v;
}

}  // namespace

std::string ParamSpec::range() const {
  std::string r;
  switch (type) {
    case ParamType::Real:
      r = interval_text(*this);
      break;
    case ParamType::Integer:
      r = std::string(even ? "even " : "") + "integer in " + interval_text(*this);
      break;
    case ParamType::Boolean:
      r = "true|false";
      break;
    case ParamType::RealList: {
      std::string n = min_count == max_count ? std::to_string(min_count)
                      : max_count == std::numeric_limits<std::size_t>::max()
                          ? std::to_string(min_count) + "+"
                          : std::to_string(min_count) + ".." + std::to_string(max_count);
      r = n + " comma-separated values in " + interval_text(*this);
      break;
    }
  }
  if (auto_allowed) r += ", or auto";
  return r;
}

ParamSpec real_param(std::string name, std::string def, double lo, double hi, bool lo_open, bool hi_open,
                     std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Real;
  s.default_value = std::move(def);
  s.lo = lo, s.hi = hi, s.lo_open = lo_open, s.hi_open = hi_open;
  s.description = std::move(description);
  return s;
}

ParamSpec int_param(std::string name, std::string def, std::int64_t lo, std::int64_t hi, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Integer;
  s.default_value = std::move(def);
  s.lo = static_cast<double>(lo), s.hi = static_cast<double>(hi);
  s.description = std::move(description);
  return s;
}

ParamSpec bool_param(std::string name, std::string def, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Boolean;
  s.default_value = std::move(def);
  s.description = std::move(description);
  return s;
}

ParamSpec list_param(std::string name, std::string def, std::size_t min_count, std::size_t max_count, double lo,
                     double hi, bool lo_open, bool hi_open, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::RealList;
  s.default_value = std::move(def);
  s.min_count = min_count, s.max_count = max_count;
  s.lo = lo, s.hi = hi, s.lo_open = lo_open, s.hi_open = hi_open;
  s.description = std::move(description);
  return s;
}

std::pair<std::string, std::string> split_setting(const std::string& family, const std::string& setting) {
  const std::size_t eq = setting.find('=');
  if (eq == std::string::npos || eq == 0)
    refuse(family, "'" + setting + "' is not of the form key=value");
  return {trim(setting.substr(0, eq)), setting.substr(eq + 1)};
}

Params resolve_params(const std::string& family, const std::vector<ParamSpec>& specs,
                      const std::map<std::string, std::string>& settings) {
  for (const auto& [key, text] : settings) {
    bool known = false;
    for (const auto& s : specs) known = known || s.name == key;
    if (!known) {
      std::string names;
      for (const auto& s : specs) names += (names.empty() ? "" : ", ") + s.name;
      refuse(family, "unknown parameter '" + key + "' (parameters: " + (names.empty() ? "none" : names) + ")");
    }
  }
  std::vector<std::string> order;
  std::map<std::string, ParamValue> values;
  for (const auto& s : specs) {
    const auto it = settings.find(s.name);
    ParamValue v = parse_value(family, s, it == settings.end() ? s.default_value : it->second);
    v.set_by_user = it != settings.end();
    order.push_back(s.name);
    values.emplace(s.name, std::move(v));
  }
  return Params(family, std::move(order), std::move(values));
}

const ParamValue& Params::value(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error(family_ + ": no parameter '" + key + "'");
  return it->second;
}

double Params::real(const std::string& key) const {
  const ParamValue& v = value(key);
  if (v.type == ParamType::Integer) return static_cast<double>(v.integer);
  if (v.type != ParamType::Real || v.is_auto) throw std::logic_error(family_ + ": '" + key + "' is not a number");
  return v.real;
}

std::int64_t Params::integer(const std::string& key) const {
  const ParamValue& v = value(key);
  if (v.type != ParamType::Integer || v.is_auto) throw std::logic_error(family_ + ": '" + key + "' is not an integer");
  return v.integer;
}

bool Params::boolean(const std::string& key) const {
  const ParamValue& v = value(key);
  if (v.type != ParamType::Boolean) throw std::logic_error(family_ + ": '" + key + "' is not a boolean");
  return v.boolean;
}

const std::vector<double>& Params::list(const std::string& key) const {
  const ParamValue& v = value(key);
  if (v.type != ParamType::RealList || v.is_auto) throw std::logic_error(family_ + ": '" + key + "' is not a list");
  return v.list;
}

bool Params::is_auto(const std::string& key) const { return value(key).is_auto; }
bool Params::set_by_user(const std::string& key) const { return value(key).set_by_user; }

nlohmann::json Params::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& key : order_) {
    const ParamValue& v = value(key);
    if (v.is_auto) {
      j[key] = "auto";
      continue;
    }
    switch (v.type) {
      case ParamType::Real: j[key] = v.real; break;
      case ParamType::Integer: j[key] = v.integer; break;
      case ParamType::Boolean: j[key] = v.boolean; break;
      case ParamType::RealList: j[key] = v.list; break;
    }
  }
  return j;
}

std::string Params::to_text() const {
  std::string s;
  for (const auto& key : order_) s += (s.empty() ? "" : " ") + key + "=" + value(key).text;
  return s;
}

}  // namespace drlab::generators
