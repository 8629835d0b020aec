#pragma once
// The data files a configuration names — aero.rfa_table, actuator.afc_table, actuator.microflap_table,
// the string keys of the registry. Their contents enter a sweep's plan fingerprint (a table edited
// between a run and its resume would mix two models in one cube), and engine/case/table_check.hpp
// parses them before any case runs.
#include <string>
#include <string_view>
#include <vector>

#include "engine/config/case_config.hpp"

namespace rs {

struct TableFile {
  std::string_view key;  // "aero.rfa_table"
  std::string path;      // as configured (relative to the working directory)
};

// The files `cfg` names, in registry order (built-in tables, empty paths, are not files).
std::vector<TableFile> table_files(const CaseConfig& cfg);

// FNV-1a (64 bits) of a file's bytes as 16 hex digits, "missing" when it cannot be read: what a plan
// fingerprint records of each table file.
std::string file_digest(const std::string& path);

}  // namespace rs
