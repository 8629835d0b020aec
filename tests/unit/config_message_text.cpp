// Suggestions and excerpts for error messages (engine/config/message_text.hpp). References: edit
// distances counted by hand, and the documented bounds (a limit, a length check before comparing).
#include <gtest/gtest.h>

#include <string>

#include "engine/config/message_text.hpp"

namespace {
using rs::closest;
using rs::edit_distance;
using rs::excerpt;

TEST(MessageText, EditDistanceCountsEditsAndTranspositions) {
  EXPECT_EQ(edit_distance("radius", "radius", 3), 0u);
  EXPECT_EQ(edit_distance("radus", "radius", 3), 1u);    // one insertion
  EXPECT_EQ(edit_distance("raidus", "radius", 3), 1u);   // one adjacent transposition
  EXPECT_EQ(edit_distance("kitten", "sitting", 3), 3u);  // the textbook pair
  EXPECT_EQ(edit_distance("", "abc", 3), 3u);
}

// Past the limit the answer is limit + 1, found from the lengths alone or from a row that is
// already too far (so a 3 MB word against a registry key costs nothing; not timed here: speed
// belongs in scripts/bench).
TEST(MessageText, EditDistanceStopsAtItsLimit) {
  EXPECT_EQ(edit_distance("kitten", "sitting", 2), 3u);
  const std::string huge(3'000'000, 'x');
  EXPECT_EQ(edit_distance(huge, "rotor.radius", 3), 4u);
  EXPECT_EQ(edit_distance(std::string(40, 'a'), std::string(40, 'b'), 3), 4u);
}

TEST(MessageText, ClosestWithinAThirdOfTheWord) {
  const std::vector<std::string_view> keys = {"rotor.radius", "rotor.chord", "flight.mu"};
  EXPECT_EQ(closest("rotor.radus", keys), "rotor.radius");
  EXPECT_EQ(closest("ROTOR.CHORD", keys, true), "rotor.chord");
  EXPECT_FALSE(closest("ROTOR.CHORD", keys, false));
  EXPECT_FALSE(closest("mu", keys));  // short words get no far-fetched suggestion
  EXPECT_FALSE(closest(std::string(3'000'000, 'x'), keys));
}

TEST(MessageText, ExcerptKeepsShortTextWhole) {
  EXPECT_EQ(excerpt("hover"), "hover");
  EXPECT_EQ(excerpt(std::string(100, 'z'), 4), "zzzz... (100 characters)");
}

}  // namespace
