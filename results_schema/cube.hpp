#pragma once
// The result cube: a netCDF-4-compatible HDF5 file written from a declarative schema
// (shared/reference/results-cube.md). One serial writer; HDF5 is never used concurrently.
//
// Layout written by CubeWriter::create:
//   /                   global attrs: Conventions="CF-1.8", rotorsweep_cube="1" (our marker), title, source,
//                       history, engine_version, git_revision, host, cmdline, started_utc, plan_fingerprint,
//                       hdf5_version, + Schema::attributes, + set_attribute() (e.g. finished_utc)
//   /<dim>              one 1-D dimension-scale dataset per Dimension: f8 values, VL-string labels, or (size
//   only)
//                       a netCDF "dimension but not a variable" scale
//   /<var>              one dataset per Variable, dims = case_dims followed by trailing dims, chunked in
//                       blocks of ~256 cases (row-major over case_dims) times the trailing dims,
//                       _FillValue (NaN for f64), units, long_name, CF flags where given
//   /provenance/config_toml, cmdline, libraries, schema   scalar VL-string datasets (schema = our own
//   serialization,
//                       read back by open() and inspect_cube())
// case_status convention (int8, CF flags): 0 = ok, 1 = failed, 2 = pending; its fill value is 2, so a case
// that was never written reads as pending. write_case() writes case_status last, after every other variable
// of the case.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rs::cube {

inline constexpr std::int8_t kStatusOk = 0;
inline constexpr std::int8_t kStatusFailed = 1;
inline constexpr std::int8_t kStatusPending = 2;
inline constexpr const char* kStatusMeanings = "ok failed pending";

struct Dimension {
  std::string name;
  std::string units, long_name;
  std::vector<double> values;       // numeric coordinate (f8), or
  std::vector<std::string> labels;  // string coordinate (VL string), or neither:
  std::size_t size = 0;             // a dimension without a coordinate variable (used only if both are empty)
  std::size_t length() const {
    return !values.empty() ? values.size() : !labels.empty() ? labels.size() : size;
  }
};

struct Variable {
  std::string name;
  std::vector<std::string> dims;  // leading "case dims" (== Schema::case_dims) then trailing dims
  enum class Type { f64, i32, i64, i8, str } type = Type::f64;
  std::string units, long_name;
  std::vector<int> flag_values;
  std::string flag_meanings;
  std::string coordinates;  // CF auxiliary coordinates, e.g. "mu phase_offset" on a sampled sweep
  std::optional<double>
      fill;  // overrides the default fill (NaN f64; netCDF defaults for ints; "" for strings)
};

struct Schema {
  std::vector<Dimension> dimensions;
  std::vector<std::string> case_dims;  // the sweep axes (grid) or {"case"}
  std::vector<Variable> variables;
  std::vector<std::pair<std::string, std::string>> attributes;
  // Fletcher32 checksums on the chunks of numeric variables (a flipped bit on disk is a read error in
  // every HDF5 and netCDF reader, not a silently wrong value; its cost: bench_cube_writer). Used by
  // create() only: an open cube keeps what it was created with. String chunks stay unfiltered: a
  // resume rewrites them with HDF5's direct chunk I/O (CubeWriter::clear_strings_except).
  bool checksums = true;
};

struct Provenance {
  std::string config_toml, cmdline, host, started_utc, engine_version, git_revision, libraries;
  std::string plan_fingerprint;
  // Names the run that created the cube; its journal carries the same id, so a resume can tell its
  // own cube (or an older copy of it) from another run's (attribute run_id).
  std::string run_id;
  std::vector<std::pair<std::string, std::string>> attributes;  // more global attributes, written at creation
};

// A cube file that cannot be written or synced (a full disk, a quota, a lost file system). Everything
// synced before it is intact; `no_space` when the file system said ENOSPC or EDQUOT.
struct CubeIoError : std::runtime_error {
  bool no_space;
  CubeIoError(const std::string& what, bool full) : std::runtime_error(what), no_space(full) {}
};

// One serial writer; HDF5 is not used concurrently. Its memory does not grow with the number of cases:
// a fixed 256 KiB metadata cache, a raw-data chunk cache of a few chunks per variable, and small HDF5
// free lists (process-wide, set by create() and open()). write_case() reuses dataspaces and
// type-conversion buffers prepared once.
//
// Crash and full-disk consistency: create() builds the whole cube under PATH.creating and renames it
// into place after a sync, so PATH is either absent or a complete, empty cube. Beside an open cube
// lies PATH.reserve, a few MiB of disk claimed up front: when a write fails for want of space the
// writer stops writing, gives the reserve back and syncs what it had, so the cube stays readable
// with every case synced before (the runner's journal says which) and the run can resume once
// there is room. The reserve is removed on close.
class CubeWriter {
 public:
  // Fails (std::runtime_error; CubeIoError for I/O) if `path` exists or the schema is inconsistent;
  // leaves nothing behind when it fails.
  static CubeWriter create(const std::string& path, const Schema&, const Provenance&);
  // Reopen for resume: reads the schema back; refuses a file that is not a rotorsweep cube.
  static CubeWriter open(const std::string& path);

  // Write one case: `index` is the position along case_dims; each numeric vector covers the variable's
  // trailing dims (row-major; NaN becomes the fill value of integer variables); strings are for str variables
  // with no trailing dims. Variables not named keep their previous contents (fill for a new case). Writing a
  // case again overwrites it. case_status, if given, is written last.
  void write_case(std::span<const std::size_t> index,
                  const std::vector<std::pair<std::string, std::vector<double>>>& numeric,
                  const std::vector<std::pair<std::string, std::string>>& strings);
  // case_status of one case alone: the commit marker of a case whose other values are synced.
  void write_status(std::span<const std::size_t> index, std::int8_t status);
  void flush();  // H5Fflush: after this returns, the written cases survive a kill -9 of the process
  // flush() and fsync: after this returns, the written cases survive a power loss. Throws CubeIoError.
  void sync();
  // After a CubeIoError: stops writing for good, gives the disk reserve back and syncs what the
  // file holds, so that it stays a readable cube. False when even that failed.
  bool salvage();
  // A copy of the cube as it stands (flushed, then copied whole to TO.part and renamed to TO): a
  // file readers can open while this writer keeps the cube itself (HDF5 allows no reader beside a
  // writer that is not SWMR, and SWMR cannot write the string variables). Throws CubeIoError.
  void snapshot(const std::string& to);
  // Flushes, syncs and closes; throws CubeIoError when that fails. The destructor closes quietly.
  void close();
  void set_attribute(const std::string& name, const std::string& value);  // e.g. finished_utc
  // case_status of every case, row-major over case_dims (what a resume reconciles with its journal).
  std::vector<std::int8_t> case_status() const;
  // Empties the string variables of every case not kept (keep: row-major over case_dims), without
  // reading what they held. A kill between flushes can leave a case's string referring to heap
  // storage that never reached the disk (HDF5 writes raw chunks before the heap on a flush); HDF5
  // cannot overwrite such a value, so a resume clears the cases it will compute again first.
  void clear_strings_except(const std::vector<bool>& keep);
  std::string plan_fingerprint() const;
  std::string run_id() const;  // empty for a cube written before run ids
  // /provenance/libraries as the run that created the cube wrote it ("oneTBB ...; kernels avx512f; hdf5
  // ...").
  std::string libraries() const;
  const Schema& schema() const;
  const std::string& path() const;

  CubeWriter(CubeWriter&&) noexcept;
  CubeWriter& operator=(CubeWriter&&) noexcept;
  ~CubeWriter();  // closes

 private:
  struct Impl;
  explicit CubeWriter(std::unique_ptr<Impl>);
  static void build_cube(Impl&, const std::string& file_name, const Schema&, const Provenance&);
  std::unique_ptr<Impl> impl_;
};

struct VariableStats {  // over finite values of a per-case scalar f64 variable
  std::string name, units;
  std::size_t count = 0;
  double min = 0, mean = 0, max = 0;
};

struct CubeSummary {
  Schema schema;
  std::size_t cases = 0, ok = 0, failed = 0, pending = 0;
  std::vector<std::string> failures;                            // "case_id: message"
  std::vector<std::pair<std::string, std::string>> attributes;  // global string attributes (provenance)
  std::vector<VariableStats> stats;
};

// Reads and checks a cube: the datasets must have the schema's shapes and case_status only the values
// 0, 1 and 2, else std::runtime_error naming the variable.
CubeSummary inspect_cube(const std::string& path);
std::string describe(const CubeSummary&);  // the text `rotorsweep inspect` prints

// The standard rotorsweep cube (issue 3). Grid sweep: `axes` become dimensions. Sampled sweep
// (`sampled_cases` set): a `case` dimension, and each axis becomes an f64 variable axis(case) (write it per
// case) listed in the `coordinates` attribute of every data variable.
Schema rotor_sweep_schema(const std::vector<Dimension>& axes, std::optional<std::size_t> sampled_cases,
                          const std::vector<std::string>& trim_variables);

// Exposed for tests and the runner's journal: (de)serialization of a Schema as text.
std::string serialize_schema(const Schema&);
Schema parse_schema(const std::string&);

}  // namespace rs::cube
