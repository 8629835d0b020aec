#pragma once
// Tables of named numeric columns in CSV (the jets' ROM table, the microflap's increments): lines
// starting with '#' and blank lines are skipped; the first other line is the header, naming each
// column exactly once, in any order, and nothing else; every following line is a row with a finite
// number in each column. Every error is an rs::ConfigError "SOURCE:LINE: column 'NAME': what".
#include <string>
#include <string_view>
#include <vector>

namespace rs {

struct NamedCsv {
  int header_line = 0;
  int last_line = 0;                      // the last line read (for messages about the whole table)
  std::vector<std::vector<double>> rows;  // values in the order of `names`
  std::vector<int> lines;                 // the line of each row
};

// expected: how the header's columns are listed in messages ("mach, alpha_deg, K_<l|m|d>_<ss|ps>").
// The table's own checks (ranges, orders, counts) are the caller's, with csv_fail.
NamedCsv read_named_csv(const std::string& text, const std::string& source,
                        const std::vector<std::string_view>& names, const std::string& expected);

[[noreturn]] void csv_fail(const std::string& source, int line, const std::string& column,
                           const std::string& what);

// A number as messages quote it: up to 10 significant digits.
std::string csv_number(double v);

}  // namespace rs
