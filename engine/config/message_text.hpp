#pragma once
// Pieces of error messages about user input: "did you mean" suggestions and excerpts of what the user
// wrote. Both are bounded whatever the input: a 3 MB key or a 10 MB string costs a length check and a
// copy of a few dozen characters, not a quadratic search or a 10 MB message.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rs {

// Optimal string alignment distance (Levenshtein plus adjacent transpositions, the commonest typo),
// or limit + 1 as soon as it is known to exceed `limit` (strings whose lengths differ by more than
// the limit are never compared).
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);

// How many edits a suggestion may be from the word: a third of it, at least 1, at most 3, so short
// words do not get far-fetched suggestions.
std::size_t suggestion_tolerance(std::string_view word);

// The candidate closest to `word` within suggestion_tolerance(word) (case-insensitive when asked), or
// nullopt. The first of equally close candidates wins.
std::optional<std::string_view> closest(std::string_view word,
                                        const std::vector<std::string_view>& candidates,
                                        bool ignore_case = false);

// `text` as a message quotes it: whole when short, else its first `max` characters and how long it was
// ("abcd... (3000000 characters)").
std::string excerpt(std::string_view text, std::size_t max = 64);

}  // namespace rs
