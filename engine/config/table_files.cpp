#include "engine/config/table_files.hpp"

#include <cstdint>
#include <cstdio>
#include <exception>

#include "engine/config/config_registry.hpp"
#include "engine/config/input_file.hpp"

namespace rs {

std::vector<TableFile> table_files(const CaseConfig& cfg) {
  std::vector<TableFile> out;
  for (const auto& k : config_keys()) {
    if (k.type != KeyType::string) continue;
    const KeyValue v = k.get(cfg);
    const auto* path = std::get_if<std::string>(&v);
    if (path && !path->empty()) out.push_back({k.name, *path});
  }
  return out;
}

std::string file_digest(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_input_file(path, kMaxTableFileBytes, "table");
  } catch (const std::exception&) {
    return "missing";
  }
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace rs
