#pragma once
// The tables a configuration names (engine/config/table_files.hpp), loaded with the loaders a case
// uses before any case runs: a missing or malformed table is a bad input (exit 2, naming the key and
// where it was set), not a failure of every case of a sweep.
#include <functional>
#include <string>
#include <string_view>

#include "engine/config/case_config.hpp"

namespace rs {

// `where(key)` says where the key was set ("spec.toml:4:1", "--set aero.rfa_table=x.csv"); a failure
// throws ConfigError "WHERE: KEY = 'PATH': <the loader's message>".
void check_table_files(const CaseConfig& cfg, const std::function<std::string(std::string_view key)>& where);

}  // namespace rs
