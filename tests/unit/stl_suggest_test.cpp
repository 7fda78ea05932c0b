// "Did you mean" suggestions, shared by the specification parser, the world and the scenario
// loader: worked cases for the distance rule and the messages.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "stl/suggest.hpp"

namespace cbfstl::stl::internal {
namespace {

const std::vector<std::string> kPlaces = {"ChargePose", "HomePose", "Platform2"};

TEST(StlSuggest, CommonTyposFindTheName) {
  EXPECT_EQ(nearest_name("HomPose", kPlaces), "HomePose");     // a dropped letter
  EXPECT_EQ(nearest_name("homepose", kPlaces), "HomePose");    // case only
  EXPECT_EQ(nearest_name("Platfrom2", kPlaces), "Platform2");  // a transposition
  EXPECT_EQ(nearest_name("widht", {{"width", "bearing"}}), "width");
}

TEST(StlSuggest, FarOrExactNamesAreNoSuggestion) {
  EXPECT_EQ(nearest_name("x", {{"y"}}), "");         // one edit, but the whole name
  EXPECT_EQ(nearest_name("Kitchen", kPlaces), "");   // nothing close
  EXPECT_EQ(nearest_name("HomePose", kPlaces), "");  // it exists: nothing to suggest
  EXPECT_EQ(nearest_name("anything", std::vector<std::string>{}), "");
}

TEST(StlSuggest, Messages) {
  EXPECT_EQ(did_you_mean("HomPose", kPlaces), " (did you mean 'HomePose'?)");
  EXPECT_EQ(did_you_mean("Kitchen", kPlaces), "");
  EXPECT_EQ(unknown_name_rule("HomPose", kPlaces),
            "unknown name 'HomPose' (did you mean 'HomePose'?)");
  EXPECT_EQ(unknown_name_rule("Kitchen", kPlaces),
            "unknown name 'Kitchen' (known: 'ChargePose' 'HomePose' 'Platform2')");
  EXPECT_EQ(unknown_name_rule("Hall", std::vector<std::string>{}),
            "unknown name 'Hall' (none defined)");
}

}  // namespace
}  // namespace cbfstl::stl::internal
