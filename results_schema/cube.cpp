#include "results_schema/cube.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "results_schema/durable_files.hpp"
#include "results_schema/hdf5_handle.hpp"
#include "results_schema/space_reserve.hpp"

namespace rs::cube {
namespace {

constexpr const char* kMarkerAttr = "rotorsweep_cube";
constexpr const char* kFormatVersion = "1";
constexpr const char* kNotAVariable = "This is a netCDF dimension but not a netCDF variable.";
// Cases per chunk of every variable (a block of the row-major case order): ~24 KiB for the 12-value
// hub loads, 2 KiB for a per-case f64.
constexpr std::size_t kCasesPerChunk = 256;
constexpr std::size_t kMetadataCacheBytes = 256 * 1024;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("cube " + path + ": " + what);
}

// What the calling thread's HDF5 error stack says of a failure: the errno a file driver recorded
// ("..., errno = 28, error message = 'No space left on device', ...") and whether a checksum failed.
struct StackFacts {
  int error_number = 0;
  bool checksum = false;
};
herr_t read_stack(unsigned, const H5E_error2_t* e, void* out) {
  auto* facts = static_cast<StackFacts*>(out);
  if (e && e->desc) {
    if (const char* p = std::strstr(e->desc, "errno = ")) facts->error_number = std::atoi(p + 8);
    if (std::strstr(e->desc, "checksum") || std::strstr(e->desc, "Fletcher32")) facts->checksum = true;
  }
  return 0;
}
StackFacts hdf5_stack() {
  StackFacts f;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, read_stack, &f);
  return f;
}

// A failed HDF5 call: a CubeIoError when the file system is full (or another system error stopped
// the driver), a plain error otherwise, which says so when a chunk's checksum did not match.
[[noreturn]] void fail_call(const std::string& path, const std::string& what) {
  const StackFacts f = hdf5_stack();
  if (is_no_space(f.error_number))
    throw CubeIoError(no_space_message(path) + " (cube " + path + ": " + what + ")", true);
  if (f.error_number != 0)
    throw CubeIoError("cube " + path + ": " + what + ": " + std::strerror(f.error_number), false);
  if (f.checksum)
    fail(path, what + ": a chunk's Fletcher32 checksum does not match: the file is damaged on disk");
  fail(path, what);
}

Hid check(hid_t id, Hid::Closer c, const std::string& path, const std::string& what) {
  if (id < 0) fail_call(path, what);
  return Hid(id, c);
}
void check(herr_t rc, const std::string& path, const std::string& what) {
  if (rc < 0) fail_call(path, what);
}

// HDF5 (Debian's build is thread-safe) keeps its error-printing setting per thread: every entry point
// that can run on a worker thread silences it again.
void quiet_hdf5() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// HDF5 keeps freed blocks on its own free lists (by default up to tens of MiB) for reuse: small
// limits keep the writer's memory flat. Process-wide, like HDF5's error stack setting above.
void limit_hdf5_free_lists() {
  constexpr int global = 128 * 1024, per_list = 32 * 1024;
  H5set_free_list_limits(global, per_list, global, per_list, global, per_list);
}

Hid scalar_space() {
  return Hid(H5Screate(H5S_SCALAR), H5Sclose);
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value,
                       const std::string& path) {
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), path, "delete attribute " + name);
  Hid t = vl_string_type();
  Hid s = scalar_space();
  Hid a = check(H5Acreate2(obj, name.c_str(), t, s, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path,
                "create attribute " + name);
  const char* p = value.c_str();
  check(H5Awrite(a, t, &p), path, "write attribute " + name);
}

template <class T>
void write_numeric_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                        const std::vector<T>& v, const std::string& path) {
  hsize_t n = v.size();
  Hid s(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid a = check(H5Acreate2(obj, name.c_str(), file_type, s, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path,
                "create attribute " + name);
  check(H5Awrite(a, mem_type, v.data()), path, "write attribute " + name);
}

std::optional<std::string> read_string_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return std::nullopt;
  Hid a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (a < 0) return std::nullopt;
  Hid ft(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(ft) != H5T_STRING) return std::nullopt;
  if (H5Tis_variable_str(ft) > 0) {
    Hid t = vl_string_type();
    char* p = nullptr;
    if (H5Aread(a, t, &p) < 0) return std::nullopt;
    std::string out = p ? p : "";
    H5free_memory(p);
    return out;
  }
  std::size_t n = H5Tget_size(ft);
  std::string buf(n, '\0');
  if (H5Aread(a, ft, buf.data()) < 0) return std::nullopt;
  buf.resize(std::strlen(buf.c_str()));
  return buf;
}

void write_string_dataset(hid_t loc, const std::string& name, const std::string& value,
                          const std::string& path, hid_t dcpl, const std::string& long_name) {
  Hid t = vl_string_type();
  Hid s = scalar_space();
  Hid d = check(H5Dcreate2(loc, name.c_str(), t, s, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose, path,
                "create dataset " + name);
  const char* p = value.c_str();
  check(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), path, "write dataset " + name);
  write_string_attr(d, "long_name", long_name, path);
}

std::string read_string_dataset(hid_t loc, const std::string& name, const std::string& path) {
  Hid d = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, path, "open dataset " + name);
  Hid t = vl_string_type();
  char* p = nullptr;
  check(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), path, "read dataset " + name);
  std::string out = p ? p : "";
  H5free_memory(p);
  return out;
}

// ---------------------------------------------------------------- types and fills
hid_t file_type(Variable::Type t) {
  switch (t) {
    case Variable::Type::f64:
      return H5T_IEEE_F64LE;
    case Variable::Type::i32:
      return H5T_STD_I32LE;
    case Variable::Type::i64:
      return H5T_STD_I64LE;
    case Variable::Type::i8:
      return H5T_STD_I8LE;
    case Variable::Type::str:
      return H5T_C_S1;  // replaced by a VL string type
  }
  return H5T_IEEE_F64LE;
}
hid_t mem_type(Variable::Type t) {
  switch (t) {
    case Variable::Type::f64:
      return H5T_NATIVE_DOUBLE;
    case Variable::Type::i32:
      return H5T_NATIVE_INT32;
    case Variable::Type::i64:
      return H5T_NATIVE_INT64;
    case Variable::Type::i8:
      return H5T_NATIVE_INT8;
    case Variable::Type::str:
      return H5T_C_S1;
  }
  return H5T_NATIVE_DOUBLE;
}

double default_fill(const Variable& v) {
  if (v.fill) return *v.fill;
  switch (v.type) {
    case Variable::Type::f64:
      return std::numeric_limits<double>::quiet_NaN();
    case Variable::Type::i32:
      return -2147483647.0;  // NC_FILL_INT
    case Variable::Type::i64:
      return -9223372036854775806.0;  // ~NC_FILL_INT64 (rounded in double)
    case Variable::Type::i8:
      return -127.0;  // NC_FILL_BYTE
    case Variable::Type::str:
      return 0.0;
  }
  return 0.0;
}
std::int64_t fill_i64(const Variable& v) {
  if (!v.fill && v.type == Variable::Type::i64) return -9223372036854775806LL;
  return static_cast<std::int64_t>(default_fill(v));
}

// One case's values converted to the variable's memory type, in a byte buffer (reused: no allocation
// once it has grown to the largest variable).
void convert_into(const Variable& v, const std::vector<double>& x, std::vector<unsigned char>& out) {
  auto put = [&]<class T>(T) {
    out.resize(x.size() * sizeof(T));
    T* p = reinterpret_cast<T*>(out.data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if constexpr (std::is_floating_point_v<T>) {
        p[i] = x[i];
      } else {
        p[i] = std::isfinite(x[i]) ? static_cast<T>(std::llround(x[i])) : static_cast<T>(fill_i64(v));
      }
    }
  };
  switch (v.type) {
    case Variable::Type::f64:
      put(double{});
      break;
    case Variable::Type::i32:
      put(std::int32_t{});
      break;
    case Variable::Type::i64:
      put(std::int64_t{});
      break;
    case Variable::Type::i8:
      put(std::int8_t{});
      break;
    case Variable::Type::str:
      out.clear();
      break;
  }
}
std::vector<unsigned char> convert(const Variable& v, const std::vector<double>& x) {
  std::vector<unsigned char> out;
  convert_into(v, x, out);
  return out;
}

// ---------------------------------------------------------------- schema text
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '\\')
      o += "\\\\";
    else if (c == '\t')
      o += "\\t";
    else if (c == '\n')
      o += "\\n";
    else
      o += c;
  }
  return o.empty() ? "\\0" : o;  // "\0" marks an empty field
}
std::string unesc(const std::string& s) {
  if (s == "\\0") return {};
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      char c = s[++i];
      o += c == 't' ? '\t' : c == 'n' ? '\n' : c;
    } else {
      o += s[i];
    }
  }
  return o;
}
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
std::string join_esc(const std::vector<std::string>& v) {
  std::string o;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) o += '\t';
    o += esc(v[i]);
  }
  return o;
}
const char* type_name(Variable::Type t) {
  switch (t) {
    case Variable::Type::f64:
      return "f64";
    case Variable::Type::i32:
      return "i32";
    case Variable::Type::i64:
      return "i64";
    case Variable::Type::i8:
      return "i8";
    case Variable::Type::str:
      return "str";
  }
  return "f64";
}
Variable::Type parse_type(const std::string& s) {
  if (s == "f64") return Variable::Type::f64;
  if (s == "i32") return Variable::Type::i32;
  if (s == "i64") return Variable::Type::i64;
  if (s == "i8") return Variable::Type::i8;
  if (s == "str") return Variable::Type::str;
  throw std::runtime_error("schema: unknown type " + s);
}
std::string fmt_double(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// ---------------------------------------------------------------- validation
void validate(const Schema& s) {
  std::map<std::string, std::size_t> dims;
  for (const auto& d : s.dimensions) {
    if (d.name.empty()) throw std::runtime_error("schema: a dimension has no name");
    if (!d.values.empty() && !d.labels.empty())
      throw std::runtime_error("schema: dimension " + d.name + " has both values and labels");
    if (d.length() == 0) throw std::runtime_error("schema: dimension " + d.name + " has length 0");
    if (d.long_name.empty()) throw std::runtime_error("schema: dimension " + d.name + " has no long_name");
    if (!dims.emplace(d.name, d.length()).second)
      throw std::runtime_error("schema: duplicate dimension " + d.name);
  }
  if (s.case_dims.empty()) throw std::runtime_error("schema: no case dimensions");
  for (const auto& c : s.case_dims)
    if (!dims.count(c)) throw std::runtime_error("schema: case dimension " + c + " is not declared");
  std::map<std::string, int> names;
  for (const auto& v : s.variables) {
    if (dims.count(v.name)) throw std::runtime_error("schema: variable " + v.name + " shadows a dimension");
    if (!names.emplace(v.name, 0).second) throw std::runtime_error("schema: duplicate variable " + v.name);
    if (v.long_name.empty()) throw std::runtime_error("schema: variable " + v.name + " has no long_name");
    if (v.units.empty() && v.type != Variable::Type::str)
      throw std::runtime_error("schema: variable " + v.name + " has no units");
    if (v.dims.size() < s.case_dims.size() ||
        !std::equal(s.case_dims.begin(), s.case_dims.end(), v.dims.begin()))
      throw std::runtime_error("schema: variable " + v.name + " must start with the case dimensions");
    for (const auto& d : v.dims)
      if (!dims.count(d))
        throw std::runtime_error("schema: variable " + v.name + " uses undeclared dim " + d);
    if (v.type == Variable::Type::str && v.dims.size() != s.case_dims.size())
      throw std::runtime_error("schema: string variable " + v.name + " may not have trailing dimensions");
  }
}

}  // namespace

// ---------------------------------------------------------------- schema (de)serialization
std::string serialize_schema(const Schema& s) {
  std::ostringstream o;
  o << "rotorsweep-schema\t1\n";
  for (const auto& d : s.dimensions) {
    o << "dim\t" << esc(d.name) << '\t' << esc(d.units) << '\t' << esc(d.long_name) << '\t' << d.size << '\n';
    if (!d.values.empty()) {
      o << "values";
      for (double x : d.values) o << '\t' << fmt_double(x);
      o << '\n';
    }
    if (!d.labels.empty()) o << "labels\t" << join_esc(d.labels) << '\n';
  }
  o << "case_dims\t" << join_esc(s.case_dims) << '\n';
  for (const auto& v : s.variables) {
    std::string fv;
    for (std::size_t i = 0; i < v.flag_values.size(); ++i) {
      if (i) fv += ',';
      fv += std::to_string(v.flag_values[i]);
    }
    o << "var\t" << esc(v.name) << '\t' << type_name(v.type) << '\t' << esc(v.units) << '\t'
      << esc(v.long_name) << '\t' << esc(fv) << '\t' << esc(v.flag_meanings) << '\t' << esc(v.coordinates)
      << '\t' << (v.fill ? fmt_double(*v.fill) : std::string("\\0")) << '\t' << join_esc(v.dims) << '\n';
  }
  for (const auto& [k, val] : s.attributes) o << "attr\t" << esc(k) << '\t' << esc(val) << '\n';
  return o.str();
}

Schema parse_schema(const std::string& text) {
  Schema s;
  std::istringstream in(text);
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto f = split(line, '\t');
    const std::string& k = f[0];
    auto need = [&](std::size_t n) {
      if (f.size() < n) throw std::runtime_error("schema: malformed line: " + line);
    };
    if (k == "rotorsweep-schema") {
      need(2);
      if (f[1] != "1") throw std::runtime_error("schema: unsupported version " + f[1]);
      header = true;
    } else if (!header) {
      throw std::runtime_error("schema: missing header");
    } else if (k == "dim") {
      need(5);
      Dimension d;
      d.name = unesc(f[1]);
      d.units = unesc(f[2]);
      d.long_name = unesc(f[3]);
      d.size = std::stoull(f[4]);
      s.dimensions.push_back(std::move(d));
    } else if (k == "values" && !s.dimensions.empty()) {
      for (std::size_t i = 1; i < f.size(); ++i) s.dimensions.back().values.push_back(std::stod(f[i]));
    } else if (k == "labels" && !s.dimensions.empty()) {
      for (std::size_t i = 1; i < f.size(); ++i) s.dimensions.back().labels.push_back(unesc(f[i]));
    } else if (k == "case_dims") {
      for (std::size_t i = 1; i < f.size(); ++i) s.case_dims.push_back(unesc(f[i]));
    } else if (k == "var") {
      need(10);
      Variable v;
      v.name = unesc(f[1]);
      v.type = parse_type(f[2]);
      v.units = unesc(f[3]);
      v.long_name = unesc(f[4]);
      for (const auto& x : split(unesc(f[5]), ','))
        if (!x.empty()) v.flag_values.push_back(std::stoi(x));
      v.flag_meanings = unesc(f[6]);
      v.coordinates = unesc(f[7]);
      if (f[8] != "\\0") v.fill = std::stod(f[8]);
      for (std::size_t i = 9; i < f.size(); ++i) v.dims.push_back(unesc(f[i]));
      s.variables.push_back(std::move(v));
    } else if (k == "attr") {
      need(3);
      s.attributes.emplace_back(unesc(f[1]), unesc(f[2]));
    } else {
      throw std::runtime_error("schema: unknown line: " + line);
    }
  }
  if (!header) throw std::runtime_error("schema: empty or missing header");
  validate(s);
  return s;
}

// ---------------------------------------------------------------- the writer
// What write_case() needs of one variable, prepared once (create / open) so that a case costs one
// hyperslab selection and one H5Dwrite per variable: no dataspace, type or buffer made per case.
struct VarIo {
  const Variable* var = nullptr;
  Hid dataset, file_space, mem_space;
  // The hyperslab of one case: start = the case index, then 0; count = 1 per case dim, then the
  // lengths of the trailing dims.
  std::vector<hsize_t> start, count;
  std::size_t n = 1;  // values per case
};

struct CubeWriter::Impl {
  std::string path;
  Schema schema;
  std::string fingerprint, run_id, libraries;
  Hid file;
  SpaceReserve reserve;          // PATH.reserve: room for the last flush (space_reserve.hpp)
  std::size_t cache_bytes = 0;   // the raw-data chunk caches of all variables: what a flush may write
  bool broken = false;           // an I/O error happened: nothing more is written
  std::optional<bool> salvaged;  // salvage() was tried: did the file become whole again
  bool closed = false;
  std::vector<VarIo> io;                        // in schema order
  std::map<std::string, std::size_t> io_index;  // variable name -> io
  std::map<std::string, std::size_t> dim_len;
  Hid dxpl;                               // our own type-conversion buffers (see make_dxpl)
  std::vector<unsigned char> tconv, bkg;  // ... these
  Hid vl_string;                          // the memory type of string variables
  std::vector<unsigned char> buf;         // one case of one variable, converted

  void index_schema() {
    for (const auto& d : schema.dimensions) dim_len[d.name] = d.length();
  }
  // HDF5 callocs a 1 MiB type-conversion buffer (and a background buffer) in every H5Dwrite that
  // converts (VL strings) unless the transfer property list supplies them: that was most of the cost
  // of a case (page faults on fresh memory). One case of one variable is at most a few KiB.
  void make_dxpl() {
    tconv.assign(kConvBytes, 0);
    bkg.assign(kConvBytes, 0);
    dxpl = Hid(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
    check(H5Pset_buffer(dxpl, kConvBytes, tconv.data(), bkg.data()), path, "set transfer buffer");
    vl_string = vl_string_type();
  }
  void prepare(const Variable& declared, Hid ds) {
    // Point into our own copy of the schema (create() walks the caller's).
    const Variable& v = *std::find_if(schema.variables.begin(), schema.variables.end(),
                                      [&](const Variable& w) { return w.name == declared.name; });
    VarIo x;
    x.var = &v;
    const std::size_t rank = v.dims.size();
    x.start.assign(rank, 0);
    x.count.assign(rank, 1);
    for (std::size_t i = schema.case_dims.size(); i < rank; ++i) {
      x.count[i] = dim_len[v.dims[i]];
      x.n *= x.count[i];
    }
    x.file_space = check(H5Dget_space(ds), H5Sclose, path, "dataspace of " + v.name);
    hsize_t hn = x.n;
    x.mem_space = check(H5Screate_simple(1, &hn, nullptr), H5Sclose, path, "memory space of " + v.name);
    x.dataset = std::move(ds);
    io_index[v.name] = io.size();
    io.push_back(std::move(x));
  }
  void open_datasets() {
    for (const auto& v : schema.variables) {
      Hid probe =
          check(H5Dopen2(file, v.name.c_str(), H5P_DEFAULT), H5Dclose, path, "open variable " + v.name);
      Hid dcpl(H5Dget_create_plist(probe), H5Pclose);
      std::vector<hsize_t> chunk(v.dims.size(), 1);
      if (H5Pget_layout(dcpl) == H5D_CHUNKED)
        H5Pget_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
      probe.reset();
      Hid dapl = chunk_cache_dapl(v, chunk);
      prepare(v, check(H5Dopen2(file, v.name.c_str(), dapl), H5Dclose, path, "open variable " + v.name));
    }
  }

  static constexpr std::size_t kConvBytes = 64 * 1024;
  static std::size_t element_bytes(const Variable& v) {
    switch (v.type) {
      case Variable::Type::f64:
      case Variable::Type::i64:
        return 8;
      case Variable::Type::i32:
        return 4;
      case Variable::Type::i8:
        return 1;
      case Variable::Type::str:
        return 16;  // a global-heap reference in the file
    }
    return 8;
  }
  // Raw-data chunk cache of one variable: a few of its chunks (the ones being filled; cases arrive
  // nearly in case_id order), not HDF5's default 1 MiB per dataset, so memory stays small and flat.
  Hid chunk_cache_dapl(const Variable& v, const std::vector<hsize_t>& chunk) {
    std::size_t bytes = element_bytes(v);
    for (hsize_t c : chunk) bytes *= static_cast<std::size_t>(c);
    const std::size_t cache = std::max<std::size_t>(4 * bytes, 4096);
    cache_bytes += cache;
    Hid dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
    check(H5Pset_chunk_cache(dapl, 101, cache, 0.75), path, "set chunk cache of " + v.name);
    return dapl;
  }
  // What the last flush after a full disk may have to write: every dirty chunk of every variable,
  // the metadata cache, new global-heap collections (strings), twice over; at least 4 MiB.
  static constexpr std::size_t kMinReserveBytes = std::size_t{4} << 20;
  std::size_t reserve_bytes() const {
    return std::max(kMinReserveBytes, 2 * (cache_bytes + kMetadataCacheBytes + (std::size_t{1} << 20)));
  }
  void claim_reserve() { reserve = SpaceReserve::claim(path + ".reserve", reserve_bytes()); }

  void usable() const {
    if (broken) throw CubeIoError("cube " + path + ": not written after an earlier I/O error", false);
  }
  // Runs an HDF5 call that writes; a failure marks the writer broken before it throws.
  template <class F>
  void writing(F&& f) {
    usable();
    quiet_hdf5();
    try {
      f();
    } catch (...) {
      broken = true;
      throw;
    }
  }
  void fsync_file() {
    void* handle = nullptr;
    check(H5Fget_vfd_handle(file, H5P_DEFAULT, &handle), path, "file handle");
    const int fd = *static_cast<int*>(handle);  // the sec2 driver's descriptor
    if (::fsync(fd) != 0) {
      const int err = errno;
      throw CubeIoError(is_no_space(err) ? no_space_message(path) + " (cube " + path + ": sync)"
                                         : "cube " + path + ": sync: " + std::strerror(err),
                        is_no_space(err));
    }
  }
};

CubeWriter::CubeWriter(std::unique_ptr<Impl> p) : impl_(std::move(p)) {}
CubeWriter::CubeWriter(CubeWriter&&) noexcept = default;
CubeWriter& CubeWriter::operator=(CubeWriter&&) noexcept = default;
CubeWriter::~CubeWriter() {
  if (!impl_ || impl_->closed) return;
  try {
    close();
  } catch (const std::exception&) {
    // A destructor cannot report; close() is the call that does.
  }
}

namespace {
Hid make_fapl() {
  Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // V18 low bound: dense attribute storage (big attributes, many scale references) and still readable by 1.8.
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
  // A fixed metadata cache of 256 KiB instead of HDF5's adaptive one (2 MiB initial, up to 32 MiB): it
  // grew with the cube (chunk-index nodes, global-heap collections of the error messages) until it
  // reached its size, so peak memory rose with the number of cases. The writer touches a few entries
  // per case; a small cache costs no measurable time (bench/bench_cube_writer.cpp).
  H5AC_cache_config_t mdc;
  mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (H5Pget_mdc_config(fapl, &mdc) >= 0) {
    mdc.set_initial_size = true;
    mdc.initial_size = mdc.max_size = kMetadataCacheBytes;
    mdc.min_size = std::min<std::size_t>(mdc.min_size, kMetadataCacheBytes);
    mdc.incr_mode = H5C_incr__off;
    mdc.flash_incr_mode = H5C_flash_incr__off;
    mdc.decr_mode = H5C_decr__off;
    H5Pset_mdc_config(fapl, &mdc);
  }
  return fapl;
}
Hid tracked(hid_t cls) {
  Hid p(H5Pcreate(cls), H5Pclose);
  if (cls != H5P_DATASET_CREATE) H5Pset_link_creation_order(p, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Pset_attr_creation_order(p, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  return p;
}
std::string hdf5_version() {
  unsigned a = 0, b = 0, c = 0;
  H5get_libversion(&a, &b, &c);
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}
}  // namespace

CubeWriter CubeWriter::create(const std::string& path, const Schema& schema, const Provenance& prov) {
  quiet_hdf5();
  limit_hdf5_free_lists();
  try {
    validate(schema);
  } catch (const std::exception& e) {
    fail(path, e.what());
  }
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    fail(path, "cannot create: it already exists");
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->schema = schema;
  impl->fingerprint = prov.plan_fingerprint;
  impl->run_id = prov.run_id;
  impl->index_schema();
  // Built under a temporary name (a leftover of a creation killed half-way is overwritten) and
  // renamed into place complete: a kill at any moment leaves PATH absent or whole.
  // The reserve comes first: a creation that runs out of space gives it back before closing, so that
  // HDF5 can write what it holds and let the file go (without the room, the close fails and the
  // library's exit-time cleanup crashed on the half-made file).
  const std::string building = path + ".creating";
  impl->reserve = SpaceReserve::claim(path + ".reserve", Impl::kMinReserveBytes);
  try {
    build_cube(*impl, building, schema, prov);
    if (impl->reserve_bytes() > Impl::kMinReserveBytes) {
      impl->reserve.release();
      impl->claim_reserve();
    }
    durable_rename(building, path);
  } catch (...) {
    impl->reserve.release();
    quiet_hdf5();
    impl->io.clear();
    impl->dxpl.reset();
    impl->vl_string.reset();
    impl->file.reset();
    ::unlink(building.c_str());
    throw;
  }
  return CubeWriter(std::move(impl));
}

void CubeWriter::build_cube(Impl& impl_ref, const std::string& file_name, const Schema& schema,
                            const Provenance& prov) {
  Impl* impl = &impl_ref;
  const std::string& path = impl->path;
  Hid fcpl = tracked(H5P_FILE_CREATE);
  Hid fapl = make_fapl();
  impl->file = check(H5Fcreate(file_name.c_str(), H5F_ACC_TRUNC, fcpl, fapl), H5Fclose, path,
                     "cannot create (is the folder writable?)");
  hid_t f = impl->file;

  // Global attributes.
  write_string_attr(f, "Conventions", "CF-1.8", path);
  write_string_attr(f, kMarkerAttr, kFormatVersion, path);
  write_string_attr(f, "title", "rotorsweep result cube", path);
  write_string_attr(f, "source", "rotorsweep " + prov.engine_version + " (git " + prov.git_revision + ")",
                    path);
  write_string_attr(f, "history", prov.started_utc + ": " + prov.cmdline, path);
  write_string_attr(f, "engine_version", prov.engine_version, path);
  write_string_attr(f, "git_revision", prov.git_revision, path);
  write_string_attr(f, "host", prov.host, path);
  write_string_attr(f, "cmdline", prov.cmdline, path);
  write_string_attr(f, "started_utc", prov.started_utc, path);
  write_string_attr(f, "plan_fingerprint", prov.plan_fingerprint, path);
  write_string_attr(f, "hdf5_version", hdf5_version(), path);
  if (!prov.run_id.empty()) write_string_attr(f, "run_id", prov.run_id, path);
  for (const auto& [k, v] : schema.attributes) write_string_attr(f, k, v, path);
  for (const auto& [k, v] : prov.attributes) write_string_attr(f, k, v, path);

  Hid dcpl_plain = tracked(H5P_DATASET_CREATE);
  {
    Hid gcpl = tracked(H5P_GROUP_CREATE);
    Hid g = check(H5Gcreate2(f, "provenance", H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, path,
                  "create /provenance");
    write_string_dataset(g, "config_toml", prov.config_toml, path, dcpl_plain,
                         "full resolved sweep spec (TOML)");
    write_string_dataset(g, "cmdline", prov.cmdline, path, dcpl_plain, "command line");
    std::string libs = prov.libraries;
    if (!libs.empty()) libs += "; ";
    libs += "hdf5 " + hdf5_version();
    write_string_dataset(g, "libraries", libs, path, dcpl_plain, "library versions");
    write_string_dataset(g, "schema", serialize_schema(schema), path, dcpl_plain,
                         "rotorsweep cube schema (internal)");
    write_string_attr(g, "long_name", "provenance of this cube", path);
  }

  // Dimensions: one scale dataset each.
  std::map<std::string, Hid> scales;
  for (const auto& d : schema.dimensions) {
    hsize_t n = d.length();
    Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Hid ds;
    if (!d.values.empty()) {
      ds = check(H5Dcreate2(f, d.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl_plain, H5P_DEFAULT),
                 H5Dclose, path, "create dimension " + d.name);
      check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data()), path,
            "write dimension " + d.name);
      check(H5DSset_scale(ds, d.name.c_str()), path, "set scale " + d.name);
    } else if (!d.labels.empty()) {
      Hid t = vl_string_type();
      ds = check(H5Dcreate2(f, d.name.c_str(), t, space, H5P_DEFAULT, dcpl_plain, H5P_DEFAULT), H5Dclose,
                 path, "create dimension " + d.name);
      std::vector<const char*> p;
      for (const auto& l : d.labels) p.push_back(l.c_str());
      check(H5Dwrite(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), path, "write dimension " + d.name);
      check(H5DSset_scale(ds, d.name.c_str()), path, "set scale " + d.name);
    } else {
      ds = check(H5Dcreate2(f, d.name.c_str(), H5T_IEEE_F32LE, space, H5P_DEFAULT, dcpl_plain, H5P_DEFAULT),
                 H5Dclose, path, "create dimension " + d.name);
      char name[128];
      std::snprintf(name, sizeof name, "%s%10d", kNotAVariable, static_cast<int>(n));
      check(H5DSset_scale(ds, name), path, "set scale " + d.name);
    }
    if (!d.values.empty() || !d.labels.empty()) {
      if (!d.units.empty()) write_string_attr(ds, "units", d.units, path);
      write_string_attr(ds, "long_name", d.long_name, path);
    }
    scales[d.name] = std::move(ds);
  }

  // Variables: chunked in blocks of about kCasesPerChunk cases, row-major over the case dims (the
  // order cases are run in), times the whole trailing dims. One case per chunk made a chunk-index
  // entry, a file allocation and a metadata-cache entry per case and per variable.
  std::vector<hsize_t> case_block(schema.case_dims.size(), 1);
  {
    std::size_t room = kCasesPerChunk;
    for (std::size_t i = schema.case_dims.size(); i-- > 0;) {
      const std::size_t len = impl->dim_len[schema.case_dims[i]];
      case_block[i] = std::min(len, room);
      room = std::max<std::size_t>(1, room / case_block[i]);
    }
  }
  impl->make_dxpl();
  for (const auto& v : schema.variables) {
    std::vector<hsize_t> shape, chunk;
    for (const auto& dn : v.dims) shape.push_back(impl->dim_len[dn]);
    chunk = case_block;
    for (std::size_t i = schema.case_dims.size(); i < v.dims.size(); ++i) chunk.push_back(shape[i]);
    Hid space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose);
    Hid dcpl = tracked(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    // Every chunk is allocated (and filled) now, so that writing a case later changes raw data in
    // place and no chunk index: a kill between flushes cannot leave an index half on disk, and a
    // cube that does not fit the disk fails here, before any case is computed. (HDF5 1.10.8 cannot
    // read a VL-string fill out of an unallocated chunk either.)
    H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_EARLY);
    H5Pset_fill_time(dcpl, H5D_FILL_TIME_ALLOC);
    Hid ftype;
    hid_t ft;
    const char* empty = "";
    if (v.type == Variable::Type::str) {
      ftype = vl_string_type();
      ft = ftype;
      H5Pset_fill_value(dcpl, ft, &empty);
    } else {
      if (schema.checksums) check(H5Pset_fletcher32(dcpl), path, "checksum filter of " + v.name);
      ft = file_type(v.type);
      std::vector<unsigned char> fb = convert(v, {default_fill(v)});
      if (v.type == Variable::Type::i64) {
        std::int64_t x = fill_i64(v);
        std::memcpy(fb.data(), &x, sizeof x);
      }
      H5Pset_fill_value(dcpl, mem_type(v.type), fb.data());
    }
    Hid dapl = impl->chunk_cache_dapl(v, chunk);
    Hid ds = check(H5Dcreate2(f, v.name.c_str(), ft, space, H5P_DEFAULT, dcpl, dapl), H5Dclose, path,
                   "create variable " + v.name);
    for (std::size_t i = 0; i < v.dims.size(); ++i)
      check(H5DSattach_scale(ds, scales[v.dims[i]], static_cast<unsigned>(i)), path,
            "attach scale " + v.dims[i] + " to " + v.name);
    // Attribute order as netCDF writers do: _FillValue first.
    if (v.type == Variable::Type::f64) {
      write_numeric_attr(ds, "_FillValue", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                         std::vector<double>{default_fill(v)}, path);
    } else if (v.type == Variable::Type::i64) {
      write_numeric_attr(ds, "_FillValue", H5T_STD_I64LE, H5T_NATIVE_INT64,
                         std::vector<std::int64_t>{fill_i64(v)}, path);
    } else if (v.type == Variable::Type::i32) {
      write_numeric_attr(ds, "_FillValue", H5T_STD_I32LE, H5T_NATIVE_INT32,
                         std::vector<std::int32_t>{static_cast<std::int32_t>(default_fill(v))}, path);
    } else if (v.type == Variable::Type::i8) {
      write_numeric_attr(ds, "_FillValue", H5T_STD_I8LE, H5T_NATIVE_INT8,
                         std::vector<std::int8_t>{static_cast<std::int8_t>(default_fill(v))}, path);
    }
    if (!v.units.empty()) write_string_attr(ds, "units", v.units, path);
    write_string_attr(ds, "long_name", v.long_name, path);
    if (!v.flag_values.empty()) {
      if (v.type == Variable::Type::i8) {
        std::vector<std::int8_t> fv(v.flag_values.begin(), v.flag_values.end());
        write_numeric_attr(ds, "flag_values", H5T_STD_I8LE, H5T_NATIVE_INT8, fv, path);
      } else {
        std::vector<std::int32_t> fv(v.flag_values.begin(), v.flag_values.end());
        write_numeric_attr(ds, "flag_values", H5T_STD_I32LE, H5T_NATIVE_INT32, fv, path);
      }
      write_string_attr(ds, "flag_meanings", v.flag_meanings, path);
    }
    if (!v.coordinates.empty()) write_string_attr(ds, "coordinates", v.coordinates, path);
    impl->prepare(v, std::move(ds));
  }
  scales.clear();
  check(H5Fflush(f, H5F_SCOPE_GLOBAL), path, "flush");
  impl->fsync_file();
}

namespace {
// A cube altered by hand or by another program must not be read as if it still matched its schema:
// every variable has the schema's shape and a type of its class, and case_status holds statuses only.
void check_layout(hid_t file, const Schema& schema, const std::string& path) {
  std::map<std::string, hsize_t> len;
  for (const auto& d : schema.dimensions) len[d.name] = d.length();
  for (const auto& v : schema.variables) {
    Hid d(H5Dopen2(file, v.name.c_str(), H5P_DEFAULT), H5Dclose);
    if (d < 0) fail(path, "variable " + v.name + " of its schema is missing");
    Hid space(H5Dget_space(d), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> shape(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank >= 0) H5Sget_simple_extent_dims(space, shape.data(), nullptr);
    std::vector<hsize_t> want;
    for (const auto& dn : v.dims) want.push_back(len[dn]);
    if (shape != want) {
      auto text = [](const std::vector<hsize_t>& x) {
        std::string t = "(";
        for (std::size_t i = 0; i < x.size(); ++i) t += (i ? ", " : "") + std::to_string(x[i]);
        return t + ")";
      };
      fail(path, "variable " + v.name + " has shape " + text(shape) + ", its schema says " + text(want));
    }
    Hid t(H5Dget_type(d), H5Tclose);
    const H5T_class_t cls = H5Tget_class(t);
    const bool ok = v.type == Variable::Type::str   ? cls == H5T_STRING
                    : v.type == Variable::Type::f64 ? cls == H5T_FLOAT
                                                    : cls == H5T_INTEGER;
    if (!ok) fail(path, "variable " + v.name + " is not of its schema's type " + type_name(v.type));
  }
}

void check_statuses(const std::vector<std::int8_t>& status, const std::string& path) {
  for (std::size_t i = 0; i < status.size(); ++i)
    if (status[i] != kStatusOk && status[i] != kStatusFailed && status[i] != kStatusPending)
      fail(path, "case_status holds " + std::to_string(status[i]) + " at position " + std::to_string(i) +
                     ": not a status (0 ok, 1 failed, 2 pending)");
}
}  // namespace

CubeWriter CubeWriter::open(const std::string& path) {
  quiet_hdf5();
  limit_hdf5_free_lists();
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file (or missing)");
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  Hid fapl = make_fapl();
  impl->file = check(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl), H5Fclose, path, "cannot open for writing");
  auto marker = read_string_attr(impl->file, kMarkerAttr);
  if (!marker) fail(path, "not a rotorsweep cube (no rotorsweep_cube attribute)");
  if (*marker != kFormatVersion) fail(path, "unsupported rotorsweep cube format " + *marker);
  try {
    Hid g = check(H5Gopen2(impl->file, "provenance", H5P_DEFAULT), H5Gclose, path, "open /provenance");
    impl->schema = parse_schema(read_string_dataset(g, "schema", path));
    impl->libraries = read_string_dataset(g, "libraries", path);
  } catch (const std::exception& e) {
    fail(path, std::string("cannot read the schema back: ") + e.what());
  }
  impl->fingerprint = read_string_attr(impl->file, "plan_fingerprint").value_or("");
  impl->run_id = read_string_attr(impl->file, "run_id").value_or("");
  check_layout(impl->file, impl->schema, path);
  impl->index_schema();
  impl->make_dxpl();
  impl->open_datasets();
  impl->claim_reserve();
  return CubeWriter(std::move(impl));
}

void CubeWriter::write_case(std::span<const std::size_t> index,
                            const std::vector<std::pair<std::string, std::vector<double>>>& numeric,
                            const std::vector<std::pair<std::string, std::string>>& strings) {
  Impl& m = *impl_;
  m.usable();
  quiet_hdf5();
  // A failed write leaves HDF5's caches dirty with what it could not write: nothing more goes in.
  auto write_failed = [&m](const std::string& what) {
    m.broken = true;
    fail_call(m.path, what);
  };
  const auto& cd = m.schema.case_dims;
  if (index.size() != cd.size())
    fail(m.path, "write_case: index has " + std::to_string(index.size()) + " entries, expected " +
                     std::to_string(cd.size()));
  for (std::size_t i = 0; i < cd.size(); ++i)
    if (index[i] >= m.dim_len[cd[i]])
      fail(m.path, "write_case: index " + std::to_string(index[i]) + " out of range for " + cd[i]);

  auto lookup = [&](const std::string& name) -> VarIo& {
    auto it = m.io_index.find(name);
    if (it == m.io_index.end()) fail(m.path, "write_case: unknown variable " + name);
    return m.io[it->second];
  };
  auto select = [&](VarIo& x) {
    for (std::size_t i = 0; i < cd.size(); ++i) x.start[i] = index[i];
    if (H5Sselect_hyperslab(x.file_space, H5S_SELECT_SET, x.start.data(), nullptr, x.count.data(), nullptr) <
        0)
      fail(m.path, "select case in " + x.var->name);
  };
  auto write_numeric = [&](const std::string& name, const std::vector<double>& x) {
    VarIo& io = lookup(name);
    const Variable& v = *io.var;
    if (v.type == Variable::Type::str) fail(m.path, "write_case: " + name + " is a string variable");
    if (x.size() != io.n)
      fail(m.path, "write_case: " + name + " needs " + std::to_string(io.n) + " values, got " +
                       std::to_string(x.size()));
    select(io);
    const void* data = x.data();
    if (v.type != Variable::Type::f64) {
      convert_into(v, x, m.buf);
      data = m.buf.data();
    }
    if (H5Dwrite(io.dataset, mem_type(v.type), io.mem_space, io.file_space, m.dxpl, data) < 0)
      write_failed("write " + name);
  };
  const std::vector<double>* status = nullptr;
  for (const auto& [name, x] : numeric) {
    if (name == "case_status") {
      status = &x;
      continue;
    }
    write_numeric(name, x);
  }
  for (const auto& [name, s] : strings) {
    VarIo& io = lookup(name);
    if (io.var->type != Variable::Type::str)
      fail(m.path, "write_case: " + name + " is not a string variable");
    select(io);
    const char* p = s.c_str();
    if (H5Dwrite(io.dataset, m.vl_string, io.mem_space, io.file_space, m.dxpl, &p) < 0)
      write_failed("write " + name);
  }
  if (status) write_numeric("case_status", *status);  // the in-file commit marker goes last
}

void CubeWriter::write_status(std::span<const std::size_t> index, std::int8_t status) {
  write_case(index, {{"case_status", {static_cast<double>(status)}}}, {});
}

void CubeWriter::flush() {
  Impl& m = *impl_;
  m.writing([&] { check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), m.path, "flush"); });
}

void CubeWriter::sync() {
  Impl& m = *impl_;
  m.writing([&] {
    check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), m.path, "flush");
    m.fsync_file();
  });
}

void CubeWriter::snapshot(const std::string& to) {
  Impl& m = *impl_;
  m.writing([&] { check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), m.path, "flush"); });
  // After the flush the file on disk is a whole HDF5 file, and it stays so while this serial writer
  // copies it: nothing else writes it.
  durable_copy(m.path, to);
}

bool CubeWriter::salvage() {
  Impl& m = *impl_;
  m.broken = true;
  if (m.salvaged) return *m.salvaged;
  if (m.closed) return false;
  m.salvaged = false;
  m.reserve.release();
  quiet_hdf5();
  // The dirty cache entries HDF5 could not write are still dirty: with the reserve's room this flush
  // writes them, and the file on disk is whole again (holding some cases not yet journaled, which a
  // resume recomputes).
  try {
    check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), m.path, "flush");
    m.fsync_file();
    m.salvaged = true;
  } catch (const std::exception&) {
  }
  return *m.salvaged;
}

void CubeWriter::close() {
  Impl& m = *impl_;
  if (m.closed) return;
  quiet_hdf5();
  std::optional<CubeIoError> error;
  if (!m.broken) {
    try {
      check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), m.path, "flush");
      m.fsync_file();
    } catch (const CubeIoError& e) {
      error = e;
    } catch (const std::exception& e) {
      error = CubeIoError(e.what(), false);
    }
  }
  // A flush that failed leaves entries HDF5 must still write before it can close the file.
  if (m.broken || error) salvage();
  m.closed = true;
  m.io.clear();
  m.dxpl.reset();
  m.vl_string.reset();
  m.file.reset();
  m.reserve.release();
  if (error) throw *error;
}

void CubeWriter::set_attribute(const std::string& name, const std::string& value) {
  Impl& m = *impl_;
  if (name == kMarkerAttr) fail(m.path, "set_attribute: " + name + " is reserved");
  m.writing([&] { write_string_attr(m.file, name, value, m.path); });
}

std::vector<std::int8_t> CubeWriter::case_status() const {
  const Impl& m = *impl_;
  quiet_hdf5();
  const auto it = m.io_index.find("case_status");
  if (it == m.io_index.end()) fail(m.path, "no case_status variable");
  const VarIo& io = m.io[it->second];
  std::size_t n = 1;
  for (const auto& c : m.schema.case_dims) n *= m.dim_len.at(c);
  std::vector<std::int8_t> out(n, kStatusPending);
  check(H5Dread(io.dataset, H5T_NATIVE_INT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), m.path,
        "read case_status");
  check_statuses(out, m.path);
  return out;
}

void CubeWriter::clear_strings_except(const std::vector<bool>& keep) {
  Impl& m = *impl_;
  m.usable();
  quiet_hdf5();
  const auto& cd = m.schema.case_dims;
  const std::size_t rank = cd.size();
  std::vector<hsize_t> dims(rank);
  std::size_t n = 1;
  for (std::size_t i = 0; i < rank; ++i) n *= dims[i] = m.dim_len.at(cd[i]);
  if (keep.size() != n)
    fail(m.path, "clear_strings_except: " + std::to_string(keep.size()) + " flags for " + std::to_string(n) +
                     " cases");
  // The file format stores a variable-length element as its length (4 bytes) and a global-heap id
  // (an address and a 4-byte index): all zero is the empty value, which refers to no heap object.
  for (VarIo& io : m.io) {
    if (io.var->type != Variable::Type::str) continue;
    Hid dcpl(H5Dget_create_plist(io.dataset), H5Pclose);
    std::vector<hsize_t> chunk(rank, 1);
    if (H5Pget_layout(dcpl) != H5D_CHUNKED || H5Pget_chunk(dcpl, static_cast<int>(rank), chunk.data()) < 0)
      fail(m.path, io.var->name + " is not chunked");
    std::size_t per_chunk = 1;
    for (hsize_t c : chunk) per_chunk *= c;
    std::vector<hsize_t> origin(rank, 0), local(rank, 0);
    std::vector<unsigned char> raw;
    for (;;) {
      hsize_t bytes = 0;
      check(H5Dget_chunk_storage_size(io.dataset, origin.data(), &bytes), m.path,
            "chunk size of " + io.var->name);
      if (bytes > 0) {
        if (bytes % per_chunk != 0)
          fail(m.path, io.var->name + ": unexpected chunk size " + std::to_string(bytes));
        const std::size_t elem = bytes / per_chunk;
        raw.assign(bytes, 0);
        std::uint32_t filters = 0;
        check(H5Dread_chunk(io.dataset, H5P_DEFAULT, origin.data(), &filters, raw.data()), m.path,
              "read chunk of " + io.var->name);
        if (filters != 0) fail(m.path, io.var->name + ": a filtered string chunk");
        bool changed = false;
        std::fill(local.begin(), local.end(), 0);
        for (std::size_t e = 0; e < per_chunk; ++e) {
          std::size_t linear = 0;
          bool inside = true;
          for (std::size_t i = 0; i < rank; ++i) {
            const hsize_t g = origin[i] + local[i];
            inside = inside && g < dims[i];
            linear = linear * static_cast<std::size_t>(dims[i]) + static_cast<std::size_t>(g);
          }
          unsigned char* p = raw.data() + e * elem;
          if (inside && !keep[linear] && std::any_of(p, p + elem, [](unsigned char b) { return b != 0; })) {
            std::fill(p, p + elem, 0);
            changed = true;
          }
          for (std::size_t i = rank; i-- > 0;) {  // next element, row-major within the chunk
            if (++local[i] < chunk[i]) break;
            local[i] = 0;
          }
        }
        if (changed)
          m.writing([&] {
            check(H5Dwrite_chunk(io.dataset, H5P_DEFAULT, 0, origin.data(), raw.size(), raw.data()), m.path,
                  "write chunk of " + io.var->name);
          });
      }
      std::size_t i = rank;  // next chunk, row-major over the chunk grid
      while (i-- > 0) {
        origin[i] += chunk[i];
        if (origin[i] < dims[i]) break;
        origin[i] = 0;
      }
      if (i == static_cast<std::size_t>(-1)) break;
    }
  }
}

std::string CubeWriter::run_id() const {
  return impl_->run_id;
}

std::string CubeWriter::libraries() const {
  return impl_->libraries;
}

std::string CubeWriter::plan_fingerprint() const {
  return impl_->fingerprint;
}
const Schema& CubeWriter::schema() const {
  return impl_->schema;
}
const std::string& CubeWriter::path() const {
  return impl_->path;
}

// ---------------------------------------------------------------- reader
namespace {
template <class T>
std::vector<T> read_all(hid_t file, const std::string& name, hid_t mtype, std::size_t n,
                        const std::string& path) {
  std::vector<T> out(n);
  Hid d = check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, path, "open " + name);
  check(H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), path, "read " + name);
  return out;
}
std::vector<std::string> read_all_strings(hid_t file, const std::string& name, std::size_t n,
                                          const std::string& path) {
  std::vector<char*> p(n, nullptr);
  Hid d = check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, path, "open " + name);
  Hid t = vl_string_type();
  check(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), path, "read " + name);
  std::vector<std::string> out;
  for (char* s : p) {
    out.emplace_back(s ? s : "");
    H5free_memory(s);
  }
  return out;
}
herr_t collect_attr(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto* out = static_cast<std::vector<std::pair<std::string, std::string>>*>(data);
  if (auto v = read_string_attr(loc, name)) out->emplace_back(name, *v);
  return 0;
}
}  // namespace

CubeSummary inspect_cube(const std::string& path) {
  quiet_hdf5();
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file (or missing)");
  Hid file = check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path, "cannot open");
  auto marker = read_string_attr(file, kMarkerAttr);
  if (!marker) fail(path, "not a rotorsweep cube (no rotorsweep_cube attribute)");
  CubeSummary s;
  try {
    Hid g = check(H5Gopen2(file, "provenance", H5P_DEFAULT), H5Gclose, path, "open /provenance");
    s.schema = parse_schema(read_string_dataset(g, "schema", path));
  } catch (const std::exception& e) {
    fail(path, std::string("cannot read the schema back: ") + e.what());
  }
  check_layout(file, s.schema, path);
  hsize_t idx = 0;
  H5Aiterate2(file, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_attr, &s.attributes);

  std::map<std::string, std::size_t> len;
  for (const auto& d : s.schema.dimensions) len[d.name] = d.length();
  std::size_t n = 1;
  for (const auto& c : s.schema.case_dims) n *= len[c];
  s.cases = n;
  auto has = [&](const std::string& name) {
    return std::any_of(s.schema.variables.begin(), s.schema.variables.end(),
                       [&](const Variable& v) { return v.name == name; });
  };
  std::vector<std::int8_t> status(n, kStatusPending);
  if (has("case_status")) status = read_all<std::int8_t>(file, "case_status", H5T_NATIVE_INT8, n, path);
  check_statuses(status, path);
  std::vector<std::int64_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i);
  if (has("case_id")) ids = read_all<std::int64_t>(file, "case_id", H5T_NATIVE_INT64, n, path);
  std::vector<std::string> msgs(n);
  if (has("error_message")) msgs = read_all_strings(file, "error_message", n, path);
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] == kStatusOk) {
      ++s.ok;
    } else if (status[i] == kStatusPending) {
      ++s.pending;
    } else {
      ++s.failed;
      s.failures.push_back(std::to_string(ids[i]) + ": " + msgs[i]);
    }
  }
  for (const auto& v : s.schema.variables) {
    if (v.type != Variable::Type::f64 || v.dims.size() != s.schema.case_dims.size()) continue;
    auto x = read_all<double>(file, v.name, H5T_NATIVE_DOUBLE, n, path);
    VariableStats st{v.name, v.units, 0, 0, 0, 0};
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || status[i] != kStatusOk) continue;
      st.min = st.count ? std::min(st.min, x[i]) : x[i];
      st.max = st.count ? std::max(st.max, x[i]) : x[i];
      sum += x[i];
      ++st.count;
    }
    if (st.count) st.mean = sum / static_cast<double>(st.count);
    s.stats.push_back(st);
  }
  return s;
}

std::string describe(const CubeSummary& s) {
  std::ostringstream o;
  auto attr = [&](const char* k) -> std::string {
    for (const auto& [n, v] : s.attributes)
      if (n == k) return v;
    return "";
  };
  o << "cube: " << attr("source") << "\n";
  for (const char* k : {"started_utc", "finished_utc", "host", "plan_fingerprint"})
    if (!attr(k).empty()) o << "  " << k << ": " << attr(k) << "\n";
  o << "axes (" << (s.schema.case_dims.size() == 1 && s.schema.case_dims[0] == "case" ? "sampled" : "grid")
    << "):\n";
  for (const auto& c : s.schema.case_dims) {
    for (const auto& d : s.schema.dimensions) {
      if (d.name != c) continue;
      o << "  " << d.name << " [" << d.length() << "]";
      if (!d.units.empty()) o << " (" << d.units << ")";
      if (!d.values.empty()) {
        auto [lo, hi] = std::minmax_element(d.values.begin(), d.values.end());
        char buf[64];
        std::snprintf(buf, sizeof buf, " %g .. %g", *lo, *hi);
        o << buf;
      } else if (!d.labels.empty()) {
        o << " " << d.labels.front() << " .. " << d.labels.back();
      }
      o << "  " << d.long_name << "\n";
    }
  }
  char pct[32];
  std::snprintf(pct, sizeof pct, "%.1f%%",
                s.cases ? 100.0 * static_cast<double>(s.ok + s.failed) / static_cast<double>(s.cases) : 0.0);
  o << "cases: " << s.cases << "  ok " << s.ok << "  failed " << s.failed << "  pending " << s.pending
    << "  (" << pct << " complete)\n";
  if (!s.failures.empty()) {
    o << "failures:\n";
    const std::size_t shown = std::min<std::size_t>(s.failures.size(), 20);
    for (std::size_t i = 0; i < shown; ++i) o << "  " << s.failures[i] << "\n";
    if (shown < s.failures.size()) o << "  ... and " << s.failures.size() - shown << " more\n";
  }
  if (!s.stats.empty()) {
    o << "summary (ok cases):\n";
    for (const auto& st : s.stats) {
      o << "  " << st.name << " [" << st.units << "]: ";
      if (!st.count) {
        o << "no values\n";
        continue;
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "min %.6g  mean %.6g  max %.6g  (n=%zu)", st.min, st.mean, st.max,
                    st.count);
      o << buf << "\n";
    }
  }
  return o.str();
}

// ---------------------------------------------------------------- the standard rotor schema
Schema rotor_sweep_schema(const std::vector<Dimension>& axes, std::optional<std::size_t> sampled_cases,
                          const std::vector<std::string>& trim_variables) {
  Schema s;
  std::string coords;
  if (sampled_cases) {
    Dimension c{"case", "1", "case index", {}, {}, 0};
    c.values.resize(*sampled_cases);
    for (std::size_t i = 0; i < *sampled_cases; ++i) c.values[i] = static_cast<double>(i);
    s.dimensions.push_back(c);
    s.case_dims = {"case"};
    for (const auto& a : axes) {
      Variable v{a.name, {"case"}, Variable::Type::f64, a.units.empty() ? "1" : a.units, a.long_name, {}, {},
                 {},     {}};
      s.variables.push_back(v);
      if (!coords.empty()) coords += ' ';
      coords += a.name;
    }
  } else {
    for (const auto& a : axes) {
      s.dimensions.push_back(a);
      s.case_dims.push_back(a.name);
    }
  }
  s.dimensions.push_back(
      {"component", "", "hub load component", {}, {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}, 0});
  s.dimensions.push_back({"reim", "", "harmonic part (cosine, sine)", {}, {"cosine", "sine"}, 0});
  s.dimensions.push_back({"trim_variable", "", "trim control", {}, trim_variables, 0});
  auto dims = [&](std::vector<std::string> trailing) {
    std::vector<std::string> d = s.case_dims;
    d.insert(d.end(), trailing.begin(), trailing.end());
    return d;
  };
  using T = Variable::Type;
  auto add = [&](std::string name, std::vector<std::string> trailing, T t, std::string units,
                 std::string ln) {
    Variable v;
    v.name = std::move(name);
    v.dims = dims(std::move(trailing));
    v.type = t;
    v.units = std::move(units);
    v.long_name = std::move(ln);
    v.coordinates = coords;
    s.variables.push_back(std::move(v));
    return &s.variables.back();
  };
  const char* load_units = "N (Fx Fy Fz), N m (Mx My Mz)";
  add("hub_loads_4p_nd", {"component", "reim"}, T::f64, "1", "N_b/rev hub loads, nondimensional");
  add("hub_loads_4p", {"component", "reim"}, T::f64, load_units, "N_b/rev hub loads");
  add("hub_loads_mean", {"component"}, T::f64, load_units, "mean (0/rev) hub loads");
  add("vibration_objective_nd", {}, T::f64, "1", "vibration objective (N_b/rev hub loads), nondimensional");
  add("CT", {}, T::f64, "1", "thrust coefficient");
  add("rotor_power_kw", {}, T::f64, "kW", "main rotor power");
  add("trim", {"trim_variable"}, T::f64, "degree", "trimmed controls");
  add("revolutions", {}, T::i32, "1", "rotor revolutions simulated");
  add("wall_time_s", {}, T::f64, "s", "wall-clock time of the case");
  Variable* st = add("case_status", {}, T::i8, "1", "case status");
  st->flag_values = {kStatusOk, kStatusFailed, kStatusPending};
  st->flag_meanings = kStatusMeanings;
  st->fill = kStatusPending;
  add("case_id", {}, T::i64, "1", "case id (stable index in the plan)");
  add("error_message", {}, T::str, "", "error message of a failed case");
  return s;
}

}  // namespace rs::cube
