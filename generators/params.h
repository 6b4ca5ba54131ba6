// Parameters of the generator families: typed specifications (what `drlab generate --list`
// prints) and values parsed from `key=value` strings (what `--set` passes).
//
// Every problem is a ParameterError whose message names the family, the key and the
// constraint that failed ("spiral: ratio=0.95: must satisfy ratio^(k-1) <= cos(2*pi/k) ..."),
// so the CLI can print it as is and exit with status 2.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace drlab::generators {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ParameterError("<family>: <message>").
[[noreturn]] void refuse(const std::string& family, const std::string& message);

enum class ParamType { Real, Integer, Boolean, RealList };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::string default_value;  // as `--set` would take it; "auto": the family chooses (see description)
  std::string description;    // meaning and unit
  // Bounds of the value (of every element, for lists); checked before the family runs.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::size_t min_count = 0, max_count = std::numeric_limits<std::size_t>::max();  // lists
  bool even = false;          // integers: must be even
  bool auto_allowed = false;  // "auto" is a valid value

  // Human-readable range, e.g. "(0, 180)", "integer in [7, 1000]", "2 values in (0, inf)".
  [[nodiscard]] std::string range() const;
};

// Builders for readable family tables.
ParamSpec real_param(std::string name, std::string def, double lo, double hi, bool lo_open, bool hi_open,
                     std::string description);
ParamSpec int_param(std::string name, std::string def, std::int64_t lo, std::int64_t hi, std::string description);
ParamSpec bool_param(std::string name, std::string def, std::string description);
ParamSpec list_param(std::string name, std::string def, std::size_t min_count, std::size_t max_count, double lo,
                     double hi, bool lo_open, bool hi_open, std::string description);

struct ParamValue {
  ParamType type = ParamType::Real;
  bool is_auto = false;
  bool set_by_user = false;
  double real = 0.0;
  std::int64_t integer = 0;
  bool boolean = false;
  std::vector<double> list;
  std::string text;  // canonical text (shortest round-trip form of numbers)
};

// The resolved parameters of one generation: every parameter of the family, from its default
// or from the user's setting, already type- and range-checked.
class Params {
 public:
  Params() = default;
  Params(std::string family, std::vector<std::string> order, std::map<std::string, ParamValue> values)
      : family_(std::move(family)), order_(std::move(order)), values_(std::move(values)) {}

  [[nodiscard]] const std::string& family() const { return family_; }
  [[nodiscard]] double real(const std::string& key) const;
  [[nodiscard]] std::int64_t integer(const std::string& key) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] const std::vector<double>& list(const std::string& key) const;
  [[nodiscard]] bool is_auto(const std::string& key) const;
  [[nodiscard]] bool set_by_user(const std::string& key) const;
  [[nodiscard]] const std::vector<std::string>& keys() const { return order_; }
  [[nodiscard]] const ParamValue& value(const std::string& key) const;

  // Typed JSON object of all parameters ("auto" values appear as the string "auto").
  [[nodiscard]] nlohmann::json to_json() const;
  // "key=value key=value ..." in specification order.
  [[nodiscard]] std::string to_text() const;

 private:
  std::string family_;
  std::vector<std::string> order_;
  std::map<std::string, ParamValue> values_;
};

// Parses `settings` (key -> text) against `specs`, filling in defaults. Throws ParameterError
// on an unknown key, a value of the wrong type, or a value out of range.
Params resolve_params(const std::string& family, const std::vector<ParamSpec>& specs,
                      const std::map<std::string, std::string>& settings);

// Splits "key=value" (the value may contain '='-free text with commas). Throws ParameterError.
std::pair<std::string, std::string> split_setting(const std::string& family, const std::string& setting);

// Shortest text that reads back as the same double (std::to_chars, %g style), e.g. "0.7", "0.001", "1e-07".
std::string shortest(double v);

}  // namespace drlab::generators
