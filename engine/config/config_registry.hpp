#pragma once
// The registry: one table that names every configuration key of rs::CaseConfig with its type, SI unit,
// allowed range, description and an accessor to the field. The loader, `rotorsweep keys`, the example
// file and docs/configuration.md are all driven from it, so a key is declared exactly once (the pattern
// of OpenFAST's *_Registry.txt files). Defaults are not repeated here: they are whatever a
// default-constructed CaseConfig holds (case_config.hpp), read back through the accessor.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/config/case_config.hpp"

namespace rs {

enum class KeyType { integer, real, boolean, string, enumeration, optional_real };

// "int", "double", "bool", "string", "enum", "optional double".
std::string_view type_name(KeyType type);

// One key's value as it moves between TOML and the struct. monostate is an unset optional_real;
// integer keys use int64_t (TOML's integer type) so out-of-range input is caught before narrowing;
// enumeration keys travel as their name.
using KeyValue = std::variant<std::monostate, std::int64_t, double, bool, std::string>;

struct Bound {
  double value;
  bool inclusive;
};

// Allowed interval of a numeric key. Either end may be open-ended (no bound). NaN and infinities are
// never inside, whatever the bounds.
struct KeyRange {
  std::optional<Bound> min;
  std::optional<Bound> max;

  bool contains(double x) const;
  // Human-readable: "> 0", ">= 0 and < 1", "any finite value".
  std::string describe() const;
};

struct KeyInfo {
  std::string_view name;  // dotted "table.key", exactly the struct group and field names
  KeyType type;
  std::string_view unit;  // SI; "1" dimensionless, "R" multiples of the main-rotor radius
  // Where the built-in default comes from (reference/physics-defaults.md): "S" sourced, "C" commonly
  // quoted, "E" engineering estimate, combinations like "S/E"; empty for numerical settings and choices.
  std::string_view confidence;
  std::string_view description;           // one line
  KeyRange range;                         // numeric keys only
  std::vector<std::string_view> choices;  // enumeration keys: allowed names, in enumerator order
  KeyValue (*get)(const CaseConfig&);
  // Stores an already validated value (the loader checks type and range first).
  void (*set)(CaseConfig&, const KeyValue&);

  std::string_view table() const { return name.substr(0, name.find('.')); }
  std::string_view key() const { return name.substr(name.find('.') + 1); }
  KeyValue default_value() const { return get(CaseConfig{}); }
};

struct TableInfo {
  std::string_view name;  // "rotor"
  std::string_view description;
};

// Every key, grouped by table in the order of case_config.hpp. A function-local static const.
const std::vector<KeyInfo>& config_keys();
// The TOML tables, in file order.
std::span<const TableInfo> config_tables();
// nullptr when the name is not a key.
const KeyInfo* find_key(std::string_view dotted_name);

// Names of the enumerations as they appear in configuration files.
std::string_view to_string(TrimMode mode);
std::string_view to_string(InflowModel model);
std::string_view to_string(IndicialSet set);
std::string_view to_string(ActuatorKind kind);

// Shortest text that reads back to the same double (std::to_chars), always a valid TOML float:
// "4.91", "-8.0", "1e-06", "nan", "inf".
std::string format_double(double x);
// A value as TOML source text: 4, 4.91, true, "propulsive"; an unset optional gives "".
std::string format_toml_value(const KeyValue& value);

}  // namespace rs
