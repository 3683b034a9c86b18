// The text-table pieces that the TRC and sensor-table kernels share (Common/Core
// MocapTextLines, MocapFileStamp). The expected values are written out by hand from the inputs.
#include "MocapFileStamp.h"
#include "MocapTestSupport.h"
#include "MocapTextLines.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace text = mocap::text;

TEST(TextLines, LineEnds)
{
  const std::string data = "a\nb\r\nc\rd";
  text::LineReader lines(data.data(), data.size());
  std::string_view line;
  std::vector<std::string> got;
  std::vector<bool> crlf;
  while (lines.Next(line))
  {
    got.emplace_back(line);
    crlf.push_back(lines.EndedCRLF());
  }
  EXPECT_EQ(got, (std::vector<std::string>{ "a", "b", "c", "d" }));
  EXPECT_EQ(crlf, (std::vector<bool>{ false, true, false, false }));
  EXPECT_EQ(lines.Line(), 4u);
  EXPECT_EQ(lines.Offset(), data.size());
  EXPECT_DOUBLE_EQ(lines.Fraction(), 1.0);
  EXPECT_EQ(text::LineText(12), "line 12");
}

TEST(TextLines, Splitting)
{
  std::vector<std::string_view> views;
  text::SplitTrimmed(" a \t\tb c\t", '\t', views);
  EXPECT_EQ(views, (std::vector<std::string_view>{ "a", "", "b c", "" }));

  views.clear();
  text::AppendWords("  x  y\tz  ", views);
  EXPECT_EQ(views, (std::vector<std::string_view>{ "x", "y\tz" })); // a tab is not a space

  std::vector<std::string> fields;
  EXPECT_TRUE(text::SplitFields(R"(a, "b,""c""" tail ,,d )", ',', fields));
  EXPECT_EQ(fields, (std::vector<std::string>{ "a", "b,\"c\"", "", "d" }));
  EXPECT_FALSE(text::SplitFields(R"(a,"open)", ',', fields));
  EXPECT_TRUE(text::SplitFields("\"q\"\t x ", '\t', fields)); // quotes only with ','
  EXPECT_EQ(fields, (std::vector<std::string>{ "\"q\"", "x" }));

  EXPECT_EQ(text::Quote("ab\tc"), "'ab?c'");
  EXPECT_EQ(text::Quote(std::string(41, 'x')), "'" + std::string(40, 'x') + "...'");
}

TEST(TextLines, Printable)
{
  EXPECT_EQ(text::Printable("LASI RKNE"), "LASI RKNE");
  EXPECT_EQ(text::Printable("tab\there"), "tab\\x09here");
  EXPECT_EQ(text::Printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(text::Printable("\x1b[31mred"), "\\x1B[31mred"); // a terminal escape, defused
  EXPECT_EQ(text::Printable("caf\xc3\xa9"), "caf\xc3\xa9");     // UTF-8 e-acute kept
  EXPECT_EQ(text::Printable("caf\xe9"), "caf\\xE9");             // Latin-1 e-acute escaped
  EXPECT_EQ(text::Printable("\xc3"), "\\xC3");                  // cut sequence
  EXPECT_EQ(text::Printable("\xc0\xaf"), "\\xC0\\xAF");          // overlong '/'
  EXPECT_EQ(text::Printable("\xed\xa0\x80"), "\\xED\\xA0\\x80"); // a UTF-16 surrogate
  EXPECT_EQ(text::Printable("\xf0\x9f\x98\x80"), "\xf0\x9f\x98\x80"); // U+1F600 kept
  EXPECT_EQ(text::Printable("\x7f"), "\\x7F");
}

TEST(TextLines, Numbers)
{
  double v = 0.0;
  auto kind = [&](const std::string& s, text::NaNSpellings sp = text::NaNSpellings::C) {
    return text::ParseNumber(s.data(), s.size(), v, sp);
  };
  using K = text::NumberKind;
  EXPECT_EQ(kind(" -2.5e1\r"), K::Value);
  EXPECT_DOUBLE_EQ(v, -25.0);
  EXPECT_EQ(kind("+.5"), K::Value);
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_EQ(kind(""), K::Blank);
  EXPECT_EQ(kind("-NaN"), K::NaN);
  EXPECT_EQ(kind("nan(ind)"), K::NaN);
  EXPECT_EQ(kind("INF"), K::Infinite);
  EXPECT_EQ(kind("1e999"), K::Infinite);
  EXPECT_EQ(kind("+"), K::Bad);
  EXPECT_EQ(kind("+-1"), K::Bad);
  EXPECT_EQ(kind("1.5x"), K::Bad);
  // MSVC's spellings only when asked for
  EXPECT_EQ(kind("1.#QNAN"), K::Bad);
  EXPECT_EQ(kind("1.#QNAN", text::NaNSpellings::CAndMSVC), K::NaN);
  EXPECT_EQ(kind("-1.#IND", text::NaNSpellings::CAndMSVC), K::NaN);
  EXPECT_EQ(kind("1.#INF", text::NaNSpellings::CAndMSVC), K::Infinite);
}

TEST(FileStamp, MatchesOnlyTheSameUnchangedFile)
{
  const std::string path = mocap::testing::WriteTemporaryFile("stamp.txt", "abc");
  const mocap::FileStamp first(path);
  EXPECT_TRUE(first.Matches(mocap::FileStamp(path)));
  EXPECT_FALSE(first.Matches(mocap::FileStamp(path + ".missing")));
  EXPECT_FALSE(mocap::FileStamp(path + ".missing").Matches(mocap::FileStamp(path + ".missing")));
  EXPECT_FALSE(first.Matches(mocap::FileStamp()));
  // same size, later time
  mocap::testing::WriteTemporaryFile("stamp.txt", "xyz");
  std::filesystem::last_write_time(
    path, std::filesystem::last_write_time(path) + std::chrono::seconds(2));
  EXPECT_FALSE(first.Matches(mocap::FileStamp(path)));
}
