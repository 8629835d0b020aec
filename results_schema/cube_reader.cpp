#include "results_schema/cube_reader.hpp"

#include <hdf5.h>

#include <stdexcept>

#include "results_schema/hdf5_handle.hpp"

namespace rs::cube {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("cube " + path + ": " + what);
}

std::string read_scalar_string(hid_t obj, bool attribute) {
  Hid t = vl_string_type();
  char* p = nullptr;
  const herr_t rc = attribute ? H5Aread(obj, t, &p) : H5Dread(obj, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
  if (rc < 0) return {};
  std::string out = p ? p : "";
  H5free_memory(p);
  return out;
}

}  // namespace

struct CubeReader::Impl {
  std::string path, schema_text;
  Hid file;
  Schema schema;
  std::size_t cases = 1;
  Hid open(const Variable& v) const {
    Hid d(H5Dopen2(file, v.name.c_str(), H5P_DEFAULT), H5Dclose);
    if (d < 0) fail(path, "no dataset " + v.name);
    return d;
  }
  std::size_t elements(const Variable& v) const {
    std::size_t n = 1;
    for (const auto& name : v.dims)
      for (const auto& d : schema.dimensions)
        if (d.name == name) n *= d.length();
    return n;
  }
};

CubeReader::CubeReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  impl_->path = path;
  impl_->file = Hid(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (impl_->file < 0)
    fail(path, "cannot be opened as an HDF5 file (missing, unreadable, or held by a writer)");
  if (attribute("rotorsweep_cube").empty()) fail(path, "is not a rotorsweep cube");
  impl_->schema_text = provenance("schema");
  try {
    impl_->schema = parse_schema(impl_->schema_text);
  } catch (const std::exception& e) {
    fail(path, std::string("its schema does not read: ") + e.what());
  }
  for (const auto& name : impl_->schema.case_dims)
    for (const auto& d : impl_->schema.dimensions)
      if (d.name == name) impl_->cases *= d.length();
}

CubeReader::CubeReader(CubeReader&&) noexcept = default;
CubeReader& CubeReader::operator=(CubeReader&&) noexcept = default;
CubeReader::~CubeReader() = default;

const std::string& CubeReader::path() const {
  return impl_->path;
}
const Schema& CubeReader::schema() const {
  return impl_->schema;
}
const std::string& CubeReader::schema_text() const {
  return impl_->schema_text;
}

std::string CubeReader::attribute(const std::string& name) const {
  if (H5Aexists(impl_->file, name.c_str()) <= 0) return {};
  Hid a(H5Aopen(impl_->file, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (a < 0) return {};
  Hid ft(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(ft) != H5T_STRING || H5Tis_variable_str(ft) <= 0) return {};
  return read_scalar_string(a, true);
}

std::vector<std::pair<std::string, std::string>> CubeReader::attributes() const {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> names;
  hsize_t at = 0;
  H5Aiterate2(
      impl_->file, H5_INDEX_NAME, H5_ITER_INC, &at,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  for (const auto& name : names) {
    const std::string v = attribute(name);
    if (!v.empty()) out.push_back({name, v});
  }
  return out;
}

std::string CubeReader::provenance(const std::string& dataset) const {
  const std::string name = "/provenance/" + dataset;
  if (H5Lexists(impl_->file, "/provenance", H5P_DEFAULT) <= 0 ||
      H5Lexists(impl_->file, name.c_str(), H5P_DEFAULT) <= 0)
    return {};
  Hid d(H5Dopen2(impl_->file, name.c_str(), H5P_DEFAULT), H5Dclose);
  return d < 0 ? std::string() : read_scalar_string(d, false);
}

std::vector<std::int8_t> CubeReader::case_status() const {
  Variable v;
  v.name = "case_status";
  v.dims = impl_->schema.case_dims;
  Hid d = impl_->open(v);
  std::vector<std::int8_t> out(impl_->cases);
  if (H5Dread(d, H5T_NATIVE_INT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(impl_->path, "case_status does not read");
  return out;
}

std::vector<double> CubeReader::numeric(const Variable& v) const {
  Hid d = impl_->open(v);
  std::vector<double> out(impl_->elements(v));
  if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(impl_->path, v.name + " does not read (a checksum error is a damaged file)");
  return out;
}

std::vector<std::string> CubeReader::strings(const Variable& v) const {
  Hid d = impl_->open(v);
  const std::size_t n = impl_->elements(v);
  std::vector<char*> raw(n, nullptr);
  Hid t = vl_string_type();
  if (H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
    fail(impl_->path, v.name + " does not read");
  std::vector<std::string> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = raw[i] ? raw[i] : "";
    H5free_memory(raw[i]);
  }
  return out;
}

}  // namespace rs::cube
