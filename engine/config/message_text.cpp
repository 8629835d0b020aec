#include "engine/config/message_text.hpp"

#include <algorithm>
#include <cctype>

namespace rs {
namespace {

char fold(char c, bool ignore_case) {
  return ignore_case ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : c;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  // Three rows of the dynamic programme: the transposition looks two rows back.
  std::vector<std::size_t> back(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    std::size_t row_min = cur[0];
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], back[j - 2] + 1);
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min > limit) return limit + 1;  // every later row is at least this far
    std::swap(back, prev);
    std::swap(prev, cur);
  }
  return std::min(prev[m], limit + 1);
}

std::size_t suggestion_tolerance(std::string_view word) {
  return std::clamp<std::size_t>(word.size() / 3, 1, 3);
}

std::optional<std::string_view> closest(std::string_view word,
                                        const std::vector<std::string_view>& candidates, bool ignore_case) {
  const std::size_t tol = suggestion_tolerance(word);
  std::size_t longest = 0;
  for (const auto c : candidates) longest = std::max(longest, c.size());
  if (word.size() > longest + tol) return std::nullopt;  // out of every candidate's reach
  std::string w(word);
  for (char& c : w) c = fold(c, ignore_case);
  std::optional<std::string_view> best;
  std::size_t best_d = tol + 1;
  std::string c_folded;
  for (const auto c : candidates) {
    c_folded.assign(c);
    for (char& ch : c_folded) ch = fold(ch, ignore_case);
    const std::size_t d = edit_distance(w, c_folded, tol);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string excerpt(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  return std::string(text.substr(0, max)) + "... (" + std::to_string(text.size()) + " characters)";
}

}  // namespace rs
