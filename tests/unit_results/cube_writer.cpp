// The result cube: create / write / reopen / inspect round trips (results_schema/cube.hpp).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "results_schema/cube.hpp"

namespace {
using namespace rs::cube;
namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  auto p = fs::temp_directory_path() / ("rs_cube_test_" + std::to_string(::getpid()) + "_" + name + ".h5");
  fs::remove(p);
  return p.string();
}

Schema grid_schema() {
  Dimension mu{"mu", "1", "advance ratio", {0.1, 0.2}, {}, 0};
  Dimension ph{"phase_offset", "degree", "actuation phase offset", {0, 90, 180}, {}, 0};
  return rotor_sweep_schema({mu, ph}, std::nullopt, {"theta_0", "theta_1c", "theta_1s"});
}
Provenance prov() {
  return {"[sweep]\nname = \"t\"\n",
          "rotorsweep sweep t.toml",
          "host",
          "2024-01-01T00:00:00Z",
          "0.1.0",
          "deadbeef",
          "tbb",
          "fp-1",
          "run-1",
          {}};
}

// Reads one element of a per-case f64 variable with HDF5 directly (independent of our reader).
std::vector<double> read_f64(const std::string& path, const std::string& var) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, var.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

std::vector<std::pair<std::string, std::vector<double>>> ok_case(double id, double obj) {
  return {{"vibration_objective_nd", {obj}},
          {"hub_loads_4p_nd", std::vector<double>(12, obj)},
          {"trim", {1, 2, 3}},
          {"case_status", {kStatusOk}},
          {"case_id", {id}}};
}

TEST(Cube, RoundTripCreateWriteReopenInspect) {
  const auto path = temp_path("roundtrip");
  {
    auto w = CubeWriter::create(path, grid_schema(), prov());
    std::size_t i0[2] = {0, 0};
    w.write_case(i0, ok_case(0, 1.5), {});
    std::size_t i1[2] = {1, 2};
    w.write_case(i1, {{"case_status", {kStatusFailed}}, {"case_id", {5}}},
                 {{"error_message", "trim diverged"}});
    w.flush();
    EXPECT_EQ(w.plan_fingerprint(), "fp-1");
  }
  {
    auto w = CubeWriter::open(path);
    EXPECT_EQ(w.plan_fingerprint(), "fp-1");
    ASSERT_EQ(w.schema().case_dims.size(), 2u);
    EXPECT_EQ(w.schema().dimensions[1].values.size(), 3u);
    std::size_t i[2] = {0, 1};
    w.write_case(i, ok_case(1, 2.5), {});
    w.set_attribute("finished_utc", "2024-01-02T00:00:00Z");
  }
  const auto s = inspect_cube(path);
  EXPECT_EQ(s.cases, 6u);
  EXPECT_EQ(s.ok, 2u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.pending, 3u);
  ASSERT_EQ(s.failures.size(), 1u);
  EXPECT_EQ(s.failures[0], "5: trim diverged");
  const auto text = describe(s);
  EXPECT_NE(text.find("mu [2]"), std::string::npos) << text;
  EXPECT_NE(text.find("failed 1"), std::string::npos) << text;
  EXPECT_NE(text.find("2024-01-02T00:00:00Z"), std::string::npos) << text;
  EXPECT_NE(text.find("vibration_objective_nd"), std::string::npos) << text;
  bool found = false;
  for (const auto& st : s.stats)
    if (st.name == "vibration_objective_nd") {
      found = true;
      EXPECT_EQ(st.count, 2u);
      EXPECT_DOUBLE_EQ(st.mean, 2.0);
    }
  EXPECT_TRUE(found);
  fs::remove(path);
}

TEST(Cube, PendingCasesReadAsFill) {
  const auto path = temp_path("pending");
  {
    auto w = CubeWriter::create(path, grid_schema(), prov());
    std::size_t i[2] = {1, 1};
    w.write_case(i, ok_case(4, 7.0), {});
  }
  const auto obj = read_f64(path, "vibration_objective_nd");
  ASSERT_EQ(obj.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    if (k == 4)
      EXPECT_EQ(obj[k], 7.0);
    else
      EXPECT_TRUE(std::isnan(obj[k])) << k;
  }
  const auto status = read_f64(path, "case_status");  // i8 converted by HDF5
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(status[k], k == 4 ? kStatusOk : kStatusPending) << k;
  const auto rev = read_f64(path, "revolutions");  // i32 never written: netCDF default fill
  EXPECT_EQ(rev[0], -2147483647.0);
  fs::remove(path);
}

TEST(Cube, WritingTheSameCaseTwiceOverwrites) {
  const auto path = temp_path("overwrite");
  {
    auto w = CubeWriter::create(path, grid_schema(), prov());
    std::size_t i[2] = {0, 2};
    w.write_case(i, {{"case_status", {kStatusFailed}}, {"case_id", {2}}}, {{"error_message", "first try"}});
    w.write_case(i, ok_case(2, 3.0), {{"error_message", ""}});
  }
  const auto s = inspect_cube(path);
  EXPECT_EQ(s.ok, 1u);
  EXPECT_EQ(s.failed, 0u);
  EXPECT_EQ(read_f64(path, "vibration_objective_nd")[2], 3.0);
  fs::remove(path);
}

TEST(Cube, SampledSweepHasCaseDimension) {
  const auto path = temp_path("sampled");
  {
    Dimension mu{"mu", "1", "advance ratio", {}, {}, 0};
    auto w = CubeWriter::create(path, rotor_sweep_schema({mu}, std::size_t{4}, {"theta_0"}), prov());
    std::size_t i[1] = {3};
    auto v = ok_case(3, 1.0);
    v[2] = {"trim", {4.0}};
    v.push_back({"mu", {0.33}});
    w.write_case(i, v, {});
  }
  const auto s = inspect_cube(path);
  ASSERT_EQ(s.schema.case_dims, std::vector<std::string>{"case"});
  EXPECT_EQ(s.cases, 4u);
  EXPECT_EQ(s.ok, 1u);
  EXPECT_EQ(read_f64(path, "mu")[3], 0.33);
  fs::remove(path);
}

TEST(Cube, CreateRefusesExistingFileAndOpenRefusesForeignFiles) {
  const auto path = temp_path("exists");
  { auto w = CubeWriter::create(path, grid_schema(), prov()); }
  EXPECT_THROW(CubeWriter::create(path, grid_schema(), prov()), std::runtime_error);

  const auto foreign = temp_path("foreign");
  hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  try {
    CubeWriter::open(foreign);
    FAIL() << "open() accepted a non-rotorsweep file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(foreign), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a rotorsweep cube"), std::string::npos) << e.what();
  }
  const auto text = temp_path("text");
  std::FILE* t = std::fopen(text.c_str(), "w");
  std::fputs("hello\n", t);
  std::fclose(t);
  EXPECT_THROW(CubeWriter::open(text), std::runtime_error);
  EXPECT_THROW(CubeWriter::open("/nonexistent/dir/x.h5"), std::runtime_error);
  EXPECT_THROW(inspect_cube(foreign), std::runtime_error);
  fs::remove(path);
  fs::remove(foreign);
  fs::remove(text);
}

TEST(Cube, FlushedCasesSurviveKill9) {
  const auto path = temp_path("kill9");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto w = CubeWriter::create(path, grid_schema(), prov());
    std::size_t i[2] = {0, 1};
    w.write_case(i, ok_case(1, 4.0), {});
    w.flush();
    ::kill(::getpid(), SIGKILL);  // no destructor, no close
  }
  int st = 0;
  ASSERT_EQ(waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(st));
  const auto s = inspect_cube(path);
  EXPECT_EQ(s.ok, 1u);
  EXPECT_EQ(read_f64(path, "vibration_objective_nd")[1], 4.0);
  { auto w = CubeWriter::open(path); }  // resumable
  fs::remove(path);
}

TEST(Cube, WriteCaseRejectsBadInput) {
  const auto path = temp_path("bad");
  auto w = CubeWriter::create(path, grid_schema(), prov());
  std::size_t out_of_range[2] = {2, 0};
  EXPECT_THROW(w.write_case(out_of_range, ok_case(0, 1), {}), std::runtime_error);
  std::size_t i[2] = {0, 0};
  EXPECT_THROW(w.write_case(i, {{"hub_loads_4p_nd", {1.0}}}, {}), std::runtime_error);  // needs 12
  EXPECT_THROW(w.write_case(i, {{"no_such_var", {1.0}}}, {}), std::runtime_error);
  EXPECT_THROW(w.write_case(i, {}, {{"CT", "x"}}), std::runtime_error);
  fs::remove(path);
}

TEST(Cube, SchemaValidationAndSerialization) {
  Schema s = grid_schema();
  s.attributes.push_back({"comment", "tab\there\nnewline \\ backslash"});
  const Schema back = parse_schema(serialize_schema(s));
  EXPECT_EQ(back.attributes, s.attributes);
  ASSERT_EQ(back.variables.size(), s.variables.size());
  for (std::size_t k = 0; k < s.variables.size(); ++k) {
    EXPECT_EQ(back.variables[k].name, s.variables[k].name);
    EXPECT_EQ(back.variables[k].dims, s.variables[k].dims);
    EXPECT_EQ(back.variables[k].fill.has_value(), s.variables[k].fill.has_value());
  }
  Schema bad = s;
  bad.variables[0].long_name.clear();
  EXPECT_THROW(CubeWriter::create(temp_path("invalid"), bad, prov()), std::runtime_error);
  bad = s;
  bad.variables[0].dims = {"component"};
  EXPECT_THROW(CubeWriter::create(temp_path("invalid2"), bad, prov()), std::runtime_error);
}

}  // namespace

namespace {
// The raw bytes of every chunk of `var`, read with HDF5's direct chunk API (what a resume rewrites).
std::vector<unsigned char> raw_chunks(const std::string& path, const std::string& var) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, var.c_str(), H5P_DEFAULT);
  hsize_t offset[2] = {0, 0}, bytes = 0;
  H5Dget_chunk_storage_size(d, offset, &bytes);
  std::vector<unsigned char> raw(bytes);
  std::uint32_t filters = 0;
  H5Dread_chunk(d, H5P_DEFAULT, offset, &filters, raw.data());
  H5Dclose(d);
  H5Fclose(f);
  return raw;
}
}  // namespace

// A cube is built under PATH.creating and renamed into place: PATH is whole or absent; a failed
// creation leaves nothing; the run id and extra provenance attributes are there from the start.
TEST(Cube, CreationIsAllOrNothing) {
  const auto path = temp_path("atomic");
  Provenance p = prov();
  p.attributes = {{"resolved_base_toml", "[rotor]\nblades = 4\n"}};
  {
    auto w = CubeWriter::create(path, grid_schema(), p);
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".creating"));
    EXPECT_TRUE(fs::exists(path + ".reserve"));  // the room for a last flush (space_reserve.hpp)
    EXPECT_EQ(w.run_id(), "run-1");
    w.close();
    EXPECT_FALSE(fs::exists(path + ".reserve"));
  }
  const auto s = inspect_cube(path);
  auto attr = [&](const std::string& k) {
    for (const auto& [n, v] : s.attributes)
      if (n == k) return v;
    return std::string("(none)");
  };
  EXPECT_EQ(attr("run_id"), "run-1");
  EXPECT_EQ(attr("resolved_base_toml"), "[rotor]\nblades = 4\n");
  EXPECT_EQ(CubeWriter::open(path).run_id(), "run-1");

  // An inconsistent schema: nothing at PATH, nothing beside it.
  const auto bad_path = temp_path("atomic_bad");
  Schema bad = grid_schema();
  bad.variables.push_back(bad.variables.front());  // a duplicate variable
  EXPECT_THROW(CubeWriter::create(bad_path, bad, prov()), std::runtime_error);
  for (const char* suffix : {"", ".creating", ".reserve"})
    EXPECT_FALSE(fs::exists(bad_path + suffix)) << suffix;
  // A folder that does not exist: the same.
  EXPECT_THROW(CubeWriter::create("/nonexistent/dir/c.h5", grid_schema(), prov()), std::runtime_error);
}

// write_status writes the status alone; case_status() reads every case back in row-major order.
TEST(Cube, StatusIsWrittenAloneAndReadBack) {
  const auto path = temp_path("status");
  auto w = CubeWriter::create(path, grid_schema(), prov());
  std::size_t i[2] = {1, 1};
  auto values = ok_case(4, 2.0);
  values.erase(values.begin() + 3);  // no case_status: the runner writes it at the commit
  w.write_case(i, values, {});
  auto st = w.case_status();
  ASSERT_EQ(st.size(), 6u);
  EXPECT_EQ(st[1 * 3 + 1], kStatusPending);
  w.write_status(i, kStatusOk);
  st = w.case_status();
  for (std::size_t k = 0; k < st.size(); ++k) EXPECT_EQ(st[k], k == 4 ? kStatusOk : kStatusPending) << k;
}

// clear_strings_except empties the string of every case not kept, in the file's own encoding (all
// zero bytes: length 0, no heap object), and leaves the kept ones readable.
TEST(Cube, ClearStringsExceptKeepsOnlyTheKept) {
  const auto path = temp_path("strings");
  {
    auto w = CubeWriter::create(path, grid_schema(), prov());
    for (std::size_t a = 0; a < 2; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        std::size_t i[2] = {a, b};
        w.write_case(i, {{"case_status", {kStatusFailed}}, {"case_id", {double(a * 3 + b)}}},
                     {{"error_message", "why " + std::to_string(a * 3 + b)}});
      }
    w.clear_strings_except({true, false, true, false, false, true});
    w.close();
  }
  const auto s = inspect_cube(path);
  ASSERT_EQ(s.failures.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const bool kept = k == 0 || k == 2 || k == 5;
    EXPECT_EQ(s.failures[k], std::to_string(k) + ": " + (kept ? "why " + std::to_string(k) : std::string()))
        << k;
  }
  // The cleared elements are all-zero on disk: 16 bytes each (4 length + 8 address + 4 index).
  const auto raw = raw_chunks(path, "error_message");
  ASSERT_EQ(raw.size(), 6u * 16u);
  for (std::size_t k : {1, 3, 4})
    for (std::size_t b = 0; b < 16; ++b) EXPECT_EQ(raw[k * 16 + b], 0) << k;
}

// A snapshot is a whole cube that another reader opens while the writer keeps the original.
TEST(Cube, SnapshotIsAReadableCopy) {
  const auto path = temp_path("snap");
  auto w = CubeWriter::create(path, grid_schema(), prov());
  std::size_t i[2] = {0, 1};
  w.write_case(i, ok_case(1, 3.0), {});
  w.snapshot(path + ".snapshot");
  const auto s = inspect_cube(path + ".snapshot");
  EXPECT_EQ(s.ok, 1u);
  EXPECT_EQ(read_f64(path + ".snapshot", "vibration_objective_nd")[1], 3.0);
  EXPECT_FALSE(fs::exists(path + ".snapshot.part"));
}

// Fletcher32 on numeric chunks: a bit flipped on disk is a read error, not a silently wrong value.
// The reference: the byte at the chunk's own file address (H5Dget_chunk_info), flipped here.
TEST(Cube, FlippedBitIsDetected) {
  const auto path = temp_path("bitflip");
  {
    auto w = CubeWriter::create(path, grid_schema(), prov());
    std::size_t i[2] = {0, 0};
    w.write_case(i, ok_case(0, 1.5), {});
    w.close();
  }
  EXPECT_NO_THROW(inspect_cube(path));
  haddr_t addr = 0;
  hsize_t size = 0;
  {
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t d = H5Dopen2(f, "vibration_objective_nd", H5P_DEFAULT);
    hsize_t offset[2] = {0, 0};
    unsigned mask = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(d, offset, &mask, &addr, &size), 0);
    hid_t dcpl = H5Dget_create_plist(d);
    EXPECT_EQ(H5Pget_nfilters(dcpl), 1);  // the checksum
    H5Pclose(dcpl);
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_GT(size, 4u);
  {
    std::FILE* fp = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(fp, nullptr);
    std::fseek(fp, static_cast<long>(addr), SEEK_SET);
    const int byte = std::fgetc(fp);
    std::fseek(fp, static_cast<long>(addr), SEEK_SET);
    std::fputc(byte ^ 0x10, fp);
    std::fclose(fp);
  }
  try {
    inspect_cube(path);
    ADD_FAILURE() << "a flipped bit was read without an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checksum does not match"), std::string::npos) << e.what();
  }
}
