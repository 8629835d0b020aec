#pragma once
// Loading a CaseConfig: built-in preset, then a TOML file, then "--set table.key=value" overrides, each
// checked against the registry (config_registry.hpp). Every failure throws rs::ConfigError naming the
// source (file:line:col, or "--set ...") and the key, and leaves the target configuration untouched.
// See docs/configuration.md for the file format and the rules.
#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "engine/config/case_config.hpp"
#include "engine/config/config_error.hpp"
#include "engine/config/config_registry.hpp"

namespace rs {

// The configuration a named preset starts from. Only "bo105" (= CaseConfig{}) exists.
CaseConfig preset_config(std::string_view name);

// Preset "bo105", then FILE (skipped when empty), then each "--set table.key=value" in order, then
// validate(). The only entry point that runs the cross-field checks for you.
CaseConfig load_case_config(const std::string& file, const std::vector<std::string>& sets);

// Reads (input_file.hpp: a file, not a folder, at most 16 MiB) and parses a TOML file; malformed
// TOML gives "file:line:col: <what toml++ expected>".
toml::table parse_toml_file(const std::string& path);
// Parses TOML text read from `path` (messages name it as parse_toml_file does).
toml::table parse_toml_text(const std::string& text, const std::string& path);

// Applies a parsed TOML document onto cfg: an optional top-level `preset = "bo105"` first (it replaces
// cfg by the preset), then every [table] key. Per-key checks only (type, range, allowed values); all
// problems of the document are reported together, in line order, and cfg is only changed if there
// were none. source_name prefixes the messages (normally the file path).
void apply_toml(CaseConfig& cfg, const toml::table& doc, const std::string& source_name);

// Applies one "table.key=value" override. The value is read as a TOML value (0.25, false, "x"); for
// string and enumeration keys a bare word is taken as the string. Messages start "--set <assignment>:".
void apply_set(CaseConfig& cfg, const std::string& assignment);

// Whole-configuration checks: every key's range again (for configurations built in code) and the
// cross-field rules (chord < radius, modes <= Ritz functions, tip Mach < 1, ...). Throws ConfigError
// listing every violation. Callers that combine apply_toml/apply_set themselves call it once at the end,
// so that intermediate states of a multi-key change are not rejected.
void validate(const CaseConfig& cfg);

// Advice that does not stop a run: settings that are unused (a frequency target overridden by a
// stiffness, a shaft angle under propulsive trim) or a first-mode frequency on a forcing harmonic.
std::vector<std::string> config_warnings(const CaseConfig& cfg);

enum class TomlStyle {
  compact,    // keys and values only: the provenance record of a resolved case
  annotated,  // each key preceded by its description, unit, allowed range and default source
};

// The fully resolved configuration, every key, as TOML. Doubles are written in their shortest
// round-trip form, so reloading gives identical bits. Unset optional keys appear as comments.
std::string to_toml(const CaseConfig& cfg, TomlStyle style = TomlStyle::compact);

// "a string", "an integer", ...: the kind of a TOML value, for error messages.
std::string toml_noun(const toml::node& n);

}  // namespace rs
