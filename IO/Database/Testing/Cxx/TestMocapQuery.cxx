#include "MocapDatabase.h"
#include "MocapQuery.h"

#include <gtest/gtest.h>

namespace
{
mocap::db::QueryRecord Walk()
{
  mocap::db::QueryRecord r;
  r.Numbers = { { "duration", 12.5 }, { "frame_rate", 120 }, { "frames", 1500 },
    { "RightKnee.max", 64.0 } };
  r.Texts = { { "tag", { "gait", "clinic" } }, { "format", { "C3D" } },
    { "name", { "walk 01" } } };
  return r;
}

bool Matches(const std::string& text, const mocap::db::QueryRecord& r)
{
  mocap::db::Query q;
  std::string error;
  EXPECT_TRUE(q.Parse(text, &mocap::db::IsQueryField, error)) << text << ": " << error;
  return q.Matches(r);
}

std::string ParseError(const std::string& text)
{
  mocap::db::Query q;
  std::string error;
  EXPECT_FALSE(q.Parse(text, &mocap::db::IsQueryField, error)) << text;
  return error;
}
} // namespace

TEST(MocapQuery, TheIssuesExample)
{
  const auto r = Walk();
  EXPECT_TRUE(Matches(
    "duration > 10 and frame_rate >= 100 and RightKnee.max > 60 and tag = 'gait'", r));
  EXPECT_FALSE(Matches("duration > 10 and frame_rate >= 100 and RightKnee.max > 70", r));
}

TEST(MocapQuery, AndBindsTighterThanOr)
{
  const auto r = Walk();
  // false and false or true = (false and false) or true
  EXPECT_TRUE(Matches("duration < 1 and frames < 1 or format = C3D", r));
  EXPECT_FALSE(Matches("duration < 1 and (frames < 1 or format = C3D)", r));
  EXPECT_TRUE(Matches("not duration < 1", r));
  EXPECT_TRUE(Matches("duration > 1 AND frames = 1500 OR NOT frames = 1", r)); // keywords
  EXPECT_NE(ParseError("DURATION > 1").find("unknown field"), std::string::npos); // fields exact
}

TEST(MocapQuery, TextsAndTags)
{
  const auto r = Walk();
  EXPECT_TRUE(Matches("tag = clinic", r));
  EXPECT_TRUE(Matches("tag != run", r));
  EXPECT_FALSE(Matches("tag != gait", r));
  EXPECT_TRUE(Matches("name = \"walk 01\"", r));
  EXPECT_TRUE(Matches("name ~ walk", r));
  EXPECT_FALSE(Matches("name ~ run", r));
}

TEST(MocapQuery, AMissingFeatureIsFalseWhateverTheOperator)
{
  auto r = Walk();
  r.Numbers.erase("RightKnee.max");
  EXPECT_FALSE(Matches("RightKnee.max > 60", r));
  EXPECT_FALSE(Matches("RightKnee.max <= 60", r));
  EXPECT_FALSE(Matches("RightKnee.max != 60", r));
  EXPECT_TRUE(Matches("not RightKnee.max > 60", r));
}

TEST(MocapQuery, AnEmptyQueryMatchesEverything)
{
  EXPECT_TRUE(Matches("", Walk()));
  EXPECT_TRUE(Matches("   ", Walk()));
}

TEST(MocapQuery, ErrorsNameTheProblemAndWhere)
{
  EXPECT_NE(ParseError("durations > 3").find("unknown field 'durations' at character 1"),
    std::string::npos);
  EXPECT_NE(ParseError("duration >").find("expected a value"), std::string::npos);
  EXPECT_NE(ParseError("duration > ten").find("is a number, and 'ten' is not"),
    std::string::npos);
  EXPECT_NE(ParseError("tag > 3").find("compares numbers"), std::string::npos);
  EXPECT_NE(ParseError("(duration > 3").find("expected ')' at the end"), std::string::npos);
  EXPECT_NE(ParseError("duration > 3 frames < 2").find("at character 14"), std::string::npos);
  EXPECT_NE(ParseError("name = 'open").find("unterminated"), std::string::npos);
  EXPECT_NE(ParseError("Elbow.max > 3").find("unknown field"), std::string::npos);
  EXPECT_NE(ParseError("RightKnee.median > 3").find("unknown field"), std::string::npos);
}
