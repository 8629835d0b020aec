// The microflap's increment table: the built-in estimate (physics-defaults.md "Microflap": +0.30,
// -0.06, +0.005 at full deployment, ESTIMATES), linear interpolation in M with clamping (the documented
// rule, docs/microflap_table.md), and errors that name the file, the line and the column.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/actuators/microflap_table.hpp"
#include "engine/config/config_error.hpp"
#include "tests/support/scratch_path.hpp"

namespace {

using rs::actuators::MicroflapTable;

TEST(MicroflapTable, BuiltinIsThePhysicsDefaultsEstimateAtEveryMach) {
  const MicroflapTable t = MicroflapTable::load("");
  EXPECT_TRUE(t.is_builtin());
  EXPECT_EQ(t.source(), "built-in estimate");
  for (double M : {0.05, 0.3, 0.6, 0.95}) {
    const auto d = t.evaluate(M);
    EXPECT_DOUBLE_EQ(d.dcl, 0.30) << M;
    EXPECT_DOUBLE_EQ(d.dcm, -0.06) << M;
    EXPECT_DOUBLE_EQ(d.dcd, 0.005) << M;
  }
}

TEST(MicroflapTable, LinearInMachAndClampedOutsideTheRows) {
  // Columns in another order than the documented one, with a comment and a blank line.
  const MicroflapTable t = MicroflapTable::parse(
      "# test\n\ndcm_full, mach ,dcl_full,dcd_full\n-0.04,0.3,0.20,0.004\n-0.08,0.5,0.40,0.008\n"
      "-0.08,0.7,0.30,0.010\n",
      "mem");
  EXPECT_EQ(t.rows(), 3);
  EXPECT_FALSE(t.is_builtin());
  const auto a = t.evaluate(0.4);  // halfway between the first two rows
  EXPECT_NEAR(a.dcl, 0.30, 1e-15);
  EXPECT_NEAR(a.dcm, -0.06, 1e-15);
  EXPECT_NEAR(a.dcd, 0.006, 1e-15);
  const auto b = t.evaluate(0.65);  // three quarters from 0.5 to 0.7
  EXPECT_NEAR(b.dcl, 0.325, 1e-15);
  EXPECT_NEAR(b.dcd, 0.0095, 1e-15);
  EXPECT_EQ(t.evaluate(0.1).dcl, 0.20);  // below the first row: the first row
  EXPECT_EQ(t.evaluate(0.9).dcl, 0.30);  // above the last: the last
  EXPECT_EQ(t.evaluate(0.5).dcl, 0.40);  // on a row: the row
}

std::string error_of(const std::string& csv) {
  try {
    MicroflapTable::parse(csv, "t.csv");
  } catch (const rs::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MicroflapTable, ErrorsNameFileLineAndColumn) {
  const std::string h = "mach,dcl_full,dcm_full,dcd_full\n";
  EXPECT_EQ(error_of("# c\n" + h + "0.3,abc,-0.06,0.005\n"),
            "t.csv:3: column 'dcl_full': 'abc' is not a finite number");
  EXPECT_EQ(error_of("mach,dcl_full,dcd_full\n0.3,0.3,0.005\n"),
            "t.csv:1: column 'dcm_full': missing from the header");
  EXPECT_EQ(error_of("mach,dcl_full,dcm_full,dcd_full,x\n"),
            "t.csv:1: column 'x': unknown column (expected mach, dcl_full, dcm_full, dcd_full)");
  EXPECT_EQ(error_of("mach,dcl_full,mach,dcm_full,dcd_full\n"),
            "t.csv:1: column 'mach': appears twice in the header");
  EXPECT_EQ(error_of(h + "0.3,0.3,-0.06\n"),
            "t.csv:2: column 'dcd_full': missing (the row has 3 fields, the header 4)");
  EXPECT_EQ(error_of(h + "0.3,0.3,-0.06,0.005,1\n"), "t.csv:2: the row has 5 fields, the header 4");
  EXPECT_EQ(error_of(h + "0.5,0.3,-0.06,0.005\n0.4,0.3,-0.06,0.005\n"),
            "t.csv:3: column 'mach': must increase from row to row: 0.4 follows 0.5 of line 2");
  EXPECT_EQ(error_of(h + "1.2,0.3,-0.06,0.005\n"), "t.csv:2: column 'mach': must be in [0, 1), got 1.2");
  EXPECT_EQ(error_of("# only a comment\n" + h), "t.csv:2: no rows after the header of line 2");
  EXPECT_EQ(error_of(""), "t.csv:0: no header line (expected mach,dcl_full,dcm_full,dcd_full)");
}

TEST(MicroflapTable, FileErrorsNameThePath) {
  const std::string path = rs::test::scratch_path("flap.csv").string();
  std::ofstream(path) << "mach,dcl_full,dcm_full,dcd_full\n0.3,0.3,nan,0.005\n";
  try {
    MicroflapTable::load(path);
    FAIL() << "no error";
  } catch (const rs::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: column 'dcm_full': 'nan' is not a finite number");
  }
  const std::string missing = rs::test::scratch_path("no-such.csv").string();
  try {
    MicroflapTable::load(missing);
    FAIL() << "no error";
  } catch (const rs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read microflap table (actuator.microflap_table) '" +
                                         missing + "'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
