// The registry itself: names, types, ranges, enum names and number formatting.
#include "engine/config/config_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>

namespace rs {
namespace {

TEST(ConfigRegistry, NamesAreUniqueDottedAndInKnownTables) {
  std::set<std::string_view> names;
  std::set<std::string_view> tables;
  for (const auto& t : config_tables()) tables.insert(t.name);
  EXPECT_EQ(tables.size(),
            11u);  // rotor blade aero flight inflow wake fuselage tail_rotor actuator control solver
  for (const auto& k : config_keys()) {
    EXPECT_TRUE(names.insert(k.name).second) << "duplicate key " << k.name;
    EXPECT_EQ(std::count(k.name.begin(), k.name.end(), '.'), 1) << k.name;
    EXPECT_TRUE(tables.count(k.table())) << k.name;
    EXPECT_FALSE(k.description.empty()) << k.name;
    EXPECT_EQ(find_key(k.name), &k);
  }
  EXPECT_EQ(find_key("rotor.radus"), nullptr);
  EXPECT_EQ(find_key("rotor"), nullptr);
}

TEST(ConfigRegistry, MandatoryKeysHaveTheirTypesAndUnits) {
  struct Expect {
    const char* name;
    KeyType type;
    const char* unit;
  };
  const Expect expected[] = {
      {"rotor.blades", KeyType::integer, "1"},
      {"rotor.radius", KeyType::real, "m"},
      {"rotor.omega", KeyType::real, "rad/s"},
      {"rotor.chord", KeyType::real, "m"},
      {"rotor.twist_deg", KeyType::real, "deg"},
      {"rotor.precone_deg", KeyType::real, "deg"},
      {"rotor.lock_number", KeyType::real, "1"},
      {"blade.flap_frequency", KeyType::real, "/rev"},
      {"blade.lag_frequency", KeyType::real, "/rev"},
      {"blade.torsion_frequency", KeyType::real, "/rev"},
      {"blade.flap_stiffness", KeyType::optional_real, "1"},
      {"blade.lag_stiffness", KeyType::optional_real, "1"},
      {"blade.torsion_stiffness", KeyType::optional_real, "1"},
      {"flight.mu", KeyType::real, "1"},
      {"flight.CW", KeyType::real, "1"},
      {"flight.trim", KeyType::enumeration, ""},
      {"flight.shaft_angle_deg", KeyType::real, "deg"},
      {"flight.density", KeyType::real, "kg/m^3"},
      {"inflow.model", KeyType::enumeration, ""},
      {"aero.indicial", KeyType::enumeration, ""},
      {"aero.dynamic_stall", KeyType::boolean, "1"},
      {"aero.rfa_table", KeyType::string, ""},
      {"aero.stations", KeyType::integer, "1"},
      {"tail_rotor.omega", KeyType::real, "rad/s"},
      {"fuselage.z_cg", KeyType::real, "R"},
      {"solver.rtol", KeyType::real, "1"},
  };
  for (const auto& e : expected) {
    const KeyInfo* k = find_key(e.name);
    ASSERT_NE(k, nullptr) << e.name;
    EXPECT_EQ(k->type, e.type) << e.name;
    EXPECT_EQ(k->unit, e.unit) << e.name;
  }
}

TEST(ConfigRegistry, DefaultsAreInsideTheirOwnRanges) {
  for (const auto& k : config_keys()) {
    const KeyValue v = k.default_value();
    if (const auto* d = std::get_if<double>(&v)) {
      EXPECT_TRUE(k.range.contains(*d)) << k.name;
    }
    if (const auto* i = std::get_if<std::int64_t>(&v)) {
      EXPECT_TRUE(k.range.contains(double(*i))) << k.name;
    }
    if (k.type == KeyType::optional_real) {
      EXPECT_TRUE(std::holds_alternative<std::monostate>(v)) << k.name;
    }
    if (k.type == KeyType::real || k.type == KeyType::integer || k.type == KeyType::optional_real) {
      EXPECT_TRUE(k.range.min || k.range.max) << k.name << " has no range";
    }
  }
}

TEST(ConfigRegistry, RangesRejectNonFiniteAndRespectOpenEnds) {
  const KeyRange mu{Bound{0, true}, Bound{1, false}};
  EXPECT_TRUE(mu.contains(0.0));
  EXPECT_TRUE(mu.contains(-0.0));
  EXPECT_TRUE(mu.contains(0.999));
  EXPECT_FALSE(mu.contains(1.0));
  EXPECT_FALSE(mu.contains(-1e-300));
  EXPECT_FALSE(mu.contains(std::numeric_limits<double>::quiet_NaN()));
  const KeyRange open{};
  EXPECT_TRUE(open.contains(-1e300));
  EXPECT_FALSE(open.contains(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(mu.describe(), ">= 0 and < 1");
  EXPECT_EQ((KeyRange{Bound{0, false}, std::nullopt}).describe(), "> 0");
  EXPECT_EQ(open.describe(), "any finite value");
  EXPECT_EQ(find_key("rotor.radius")->range.describe(), "> 0 and <= 50");
  EXPECT_EQ(find_key("flight.CW")->range.describe(), ">= 1e-04 and < 0.05");
  EXPECT_EQ(find_key("rotor.blades")->range.describe(), ">= 2 and <= 8");
  EXPECT_EQ(find_key("aero.stations")->range.describe(), ">= 3 and <= 200");
}

TEST(ConfigRegistry, EnumNamesMapToTheRightEnumerators) {
  EXPECT_EQ(to_string(TrimMode::propulsive), "propulsive");
  EXPECT_EQ(to_string(TrimMode::windtunnel), "windtunnel");
  EXPECT_EQ(to_string(InflowModel::uniform), "uniform");
  EXPECT_EQ(to_string(InflowModel::linear), "linear");
  EXPECT_EQ(to_string(IndicialSet::leishman_nguyen), "leishman_nguyen");
  EXPECT_EQ(to_string(IndicialSet::jones), "jones");

  CaseConfig c;
  find_key("flight.trim")->set(c, std::string("windtunnel"));
  EXPECT_EQ(c.flight.trim, TrimMode::windtunnel);
  find_key("inflow.model")->set(c, std::string("linear"));
  EXPECT_EQ(c.inflow.model, InflowModel::linear);
  find_key("aero.indicial")->set(c, std::string("jones"));
  EXPECT_EQ(c.aero.indicial, IndicialSet::jones);
  EXPECT_EQ(std::get<std::string>(find_key("aero.indicial")->get(c)), "jones");
  EXPECT_EQ(std::get<std::string>(find_key("aero.indicial")->default_value()), "leishman_nguyen");
}

TEST(ConfigRegistry, AccessorsReachTheirFields) {
  CaseConfig c;
  find_key("rotor.radius")->set(c, 5.5);
  find_key("tail_rotor.radius")->set(c, 1.5);
  find_key("rotor.blades")->set(c, std::int64_t{5});
  find_key("blade.lag_stiffness")->set(c, 0.02);
  find_key("aero.reverse_flow")->set(c, false);
  find_key("aero.rfa_table")->set(c, std::string("x.csv"));
  EXPECT_EQ(c.rotor.radius, 5.5);
  EXPECT_EQ(c.tail_rotor.radius, 1.5);
  EXPECT_EQ(c.rotor.blades, 5);
  EXPECT_EQ(c.blade.lag_stiffness, 0.02);
  EXPECT_FALSE(c.blade.flap_stiffness.has_value());
  EXPECT_FALSE(c.aero.reverse_flow);
  EXPECT_EQ(c.aero.rfa_table, "x.csv");
  find_key("blade.lag_stiffness")->set(c, std::monostate{});
  EXPECT_FALSE(c.blade.lag_stiffness.has_value());
}

TEST(ConfigRegistry, DoublesFormatAsRoundTripTomlFloats) {
  EXPECT_EQ(format_double(4.91), "4.91");
  EXPECT_EQ(format_double(-8.0), "-8.0");
  EXPECT_EQ(format_double(0.0), "0.0");
  EXPECT_EQ(format_double(1e-6), "1e-06");
  EXPECT_EQ(format_double(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_double(-std::numeric_limits<double>::infinity()), "-inf");
  for (const double x : {0.1 + 0.2, 1.0 / 3.0, 5e-324, 1.7976931348623157e308, -2.86, 44.4}) {
    EXPECT_EQ(std::strtod(format_double(x).c_str(), nullptr), x) << format_double(x);
  }
  EXPECT_EQ(format_toml_value(KeyValue{std::string("a\"b\\c\n\x01")}), "\"a\\\"b\\\\c\\n\\u0001\"");
  EXPECT_EQ(format_toml_value(KeyValue{std::int64_t{-3}}), "-3");
  EXPECT_EQ(format_toml_value(KeyValue{true}), "true");
  EXPECT_EQ(format_toml_value(KeyValue{}), "");
}

}  // namespace
}  // namespace rs
