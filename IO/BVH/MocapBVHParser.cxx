#include "MocapBVHParser.h"

#include "MocapParallel.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string_view>

namespace mocap
{
namespace bvh
{
namespace
{
bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Parses one finite number that fills the whole token (a leading '+' is allowed).
bool ParseNumber(std::string_view token, double& value)
{
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+')
  {
    ++first;
  }
  if (first == last)
  {
    return false;
  }
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last && std::isfinite(value);
}

std::string Quote(std::string_view token)
{
  constexpr std::size_t shown = 40;
  std::string text(token.substr(0, shown));
  for (char& c : text)
  {
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
    {
      c = '?';
    }
  }
  return "'" + text + (token.size() > shown ? "...'" : "'");
}

// Whitespace-separated tokens of the hierarchy, with the line each is on.
class Tokenizer
{
public:
  Tokenizer(const char* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  // The next token, or an empty view at the end of the buffer.
  std::string_view Next()
  {
    this->SkipSpace();
    const std::size_t start = this->Position;
    while (this->Position < this->Size && !IsSpace(this->Data[this->Position]) &&
           this->Data[this->Position] != '\n')
    {
      ++this->Position;
    }
    this->TokenLine = this->Line;
    return std::string_view(this->Data + start, this->Position - start);
  }

  // The rest of the current line, trimmed (used for joint names, which may hold spaces).
  std::string_view RestOfLine()
  {
    while (this->Position < this->Size && IsSpace(this->Data[this->Position]))
    {
      ++this->Position;
    }
    const std::size_t start = this->Position;
    while (this->Position < this->Size && this->Data[this->Position] != '\n')
    {
      ++this->Position;
    }
    std::size_t end = this->Position;
    while (end > start && IsSpace(this->Data[end - 1]))
    {
      --end;
    }
    this->TokenLine = this->Line;
    return std::string_view(this->Data + start, end - start);
  }

  // Moves to the start of the next line.
  void SkipLine()
  {
    while (this->Position < this->Size && this->Data[this->Position] != '\n')
    {
      ++this->Position;
    }
  }

  std::size_t LineOfToken() const { return this->TokenLine; }
  std::size_t CurrentLine() const { return this->Line; }
  std::size_t Position = 0;

private:
  void SkipSpace()
  {
    while (this->Position < this->Size)
    {
      const char c = this->Data[this->Position];
      if (c == '\n')
      {
        ++this->Line;
      }
      else if (!IsSpace(c))
      {
        break;
      }
      ++this->Position;
    }
  }

  const char* Data;
  std::size_t Size;
  std::size_t Line = 1;
  std::size_t TokenLine = 1;
};

bool ChannelFromName(std::string_view name, Channel& channel)
{
  static const char* names[] = { "Xposition", "Yposition", "Zposition",
                                 "Xrotation", "Yrotation", "Zrotation" };
  for (int i = 0; i < 6; ++i)
  {
    if (name.size() == std::strlen(names[i]) &&
        std::equal(name.begin(), name.end(), names[i],
                   [](char a, char b) { return std::tolower(a) == std::tolower(b); }))
    {
      channel = static_cast<Channel>(i);
      return true;
    }
  }
  return false;
}

std::string AtLine(std::size_t line, const std::string& message)
{
  std::ostringstream s;
  s << "line " << line << ": " << message;
  return s.str();
}
} // namespace

const char* ChannelName(Channel channel)
{
  static const char* names[] = { "Xposition", "Yposition", "Zposition",
                                 "Xrotation", "Yrotation", "Zrotation" };
  return names[static_cast<int>(channel)];
}

double Document::FrameRate() const
{
  if (!(this->FrameTime > 0.0))
  {
    return 0.0;
  }
  const double rate = 1.0 / this->FrameTime;
  const double nearest = std::round(rate);
  const std::size_t point = this->FrameTimeText.find('.');
  if (nearest >= 1.0 && point != std::string::npos)
  {
    std::size_t digits = 0;
    while (point + 1 + digits < this->FrameTimeText.size() &&
           std::isdigit(static_cast<unsigned char>(this->FrameTimeText[point + 1 + digits])))
    {
      ++digits;
    }
    const double halfUlpOfText = 0.5 * std::pow(10.0, -static_cast<double>(digits));
    if (std::abs(this->FrameTime - 1.0 / nearest) <= halfUlpOfText)
    {
      return nearest;
    }
  }
  return rate;
}

namespace
{
// The sections of a BVH file, each returning false with `error` = "line N: ..." on failure.
bool ParseHierarchy(Tokenizer& tokens, Document& doc, std::string& error, const Limits& limits)
{
  auto fail = [&](const std::string& message)
  {
    error = AtLine(tokens.LineOfToken(), message);
    return false;
  };
  std::string_view token = tokens.Next();
  if (token != "HIERARCHY")
  {
    return fail("expected HIERARCHY at the start of a BVH file, found " +
                (token.empty() ? std::string("nothing") : Quote(token)));
  }

  // An explicit stack instead of recursion: a file nested a million levels deep must not
  // overflow the call stack.
  std::vector<int> open; // joints whose '{' is open
  bool inEndSite = false;
  int endSiteOf = -1;
  auto tooMany = [&]() { return static_cast<int>(doc.Joints.size()) >= limits.MaxJoints; };
  const std::string tooManyText = "more than " + std::to_string(limits.MaxJoints) + " joints";
  for (token = tokens.Next();; token = tokens.Next())
  {
    if (token.empty())
    {
      return fail(open.empty() && !doc.Joints.empty() ? "the file ends before MOTION"
                                                      : "the file ends inside the hierarchy");
    }
    if (token == "ROOT" || token == "JOINT")
    {
      const bool root = token == "ROOT";
      if (inEndSite)
      {
        return fail("an End Site cannot have child joints");
      }
      if (root != open.empty())
      {
        return fail(root ? "ROOT inside another joint" : "JOINT outside any ROOT");
      }
      std::string_view name = tokens.RestOfLine();
      bool braceOnLine = false;
      if (name.size() >= 1 && name.back() == '{')
      {
        braceOnLine = true;
        name.remove_suffix(1);
        while (!name.empty() && IsSpace(name.back()))
        {
          name.remove_suffix(1);
        }
      }
      if (name.empty())
      {
        return fail(std::string(root ? "ROOT" : "JOINT") + " without a name");
      }
      if (static_cast<int>(name.size()) > limits.MaxNameLength)
      {
        return fail("a joint name longer than " + std::to_string(limits.MaxNameLength));
      }
      if (tooMany())
      {
        return fail(tooManyText);
      }
      Joint joint;
      joint.Name = std::string(name);
      joint.Parent = open.empty() ? -1 : open.back();
      doc.Joints.push_back(joint);
      if (!braceOnLine && (token = tokens.Next()) != "{")
      {
        return fail("expected '{' after " + Quote(joint.Name) + ", found " + Quote(token));
      }
      open.push_back(static_cast<int>(doc.Joints.size()) - 1);
    }
    else if (token == "End")
    {
      if (open.empty() || inEndSite)
      {
        return fail("End Site outside a joint");
      }
      if ((token = tokens.Next()) != "Site")
      {
        return fail("expected 'End Site', found 'End " + std::string(token) + "'");
      }
      if ((token = tokens.Next()) != "{")
      {
        return fail("expected '{' after End Site, found " + Quote(token));
      }
      if (tooMany())
      {
        return fail(tooManyText);
      }
      Joint site;
      site.Parent = open.back();
      site.Name = doc.Joints[site.Parent].Name + "_End";
      site.EndSite = true;
      doc.Joints.push_back(site);
      inEndSite = true;
      endSiteOf = static_cast<int>(doc.Joints.size()) - 1;
    }
    else if (token == "OFFSET")
    {
      if (open.empty())
      {
        return fail("OFFSET outside a joint");
      }
      Joint& joint = doc.Joints[inEndSite ? endSiteOf : open.back()];
      for (double& value : joint.Offset)
      {
        token = tokens.Next();
        if (!ParseNumber(token, value))
        {
          return fail("OFFSET of " + Quote(joint.Name) + " needs 3 finite numbers, found " +
                      Quote(token));
        }
      }
    }
    else if (token == "CHANNELS")
    {
      if (open.empty() || inEndSite)
      {
        return fail(inEndSite ? "an End Site has no CHANNELS" : "CHANNELS outside a joint");
      }
      Joint& joint = doc.Joints[open.back()];
      if (!joint.Channels.empty())
      {
        return fail("a second CHANNELS line for " + Quote(joint.Name));
      }
      token = tokens.Next();
      double count = 0;
      if (!ParseNumber(token, count) || count < 0 || count > 6 || count != std::floor(count))
      {
        return fail("CHANNELS of " + Quote(joint.Name) + " needs a count from 0 to 6, found " +
                    Quote(token));
      }
      joint.FirstChannel = doc.ChannelCount;
      for (int c = 0; c < static_cast<int>(count); ++c)
      {
        token = tokens.Next();
        Channel channel;
        if (!ChannelFromName(token, channel))
        {
          return fail("unknown channel " + Quote(token) + " on " + Quote(joint.Name));
        }
        if (std::find(joint.Channels.begin(), joint.Channels.end(), channel) !=
            joint.Channels.end())
        {
          return fail("channel " + Quote(token) + " twice on " + Quote(joint.Name));
        }
        joint.Channels.push_back(channel);
      }
      doc.ChannelCount += static_cast<int>(count);
    }
    else if (token == "}")
    {
      if (inEndSite)
      {
        inEndSite = false;
      }
      else if (open.empty())
      {
        return fail("unmatched '}'");
      }
      else
      {
        open.pop_back();
      }
    }
    else if (token == "MOTION")
    {
      if (!open.empty() || inEndSite)
      {
        return fail("MOTION before the hierarchy is closed (missing '}')");
      }
      if (doc.Joints.empty())
      {
        return fail("the hierarchy has no ROOT");
      }
      return true;
    }
    else
    {
      return fail("unexpected " + Quote(token) + " in the hierarchy");
    }
  }
}

// The value after a "Key:" keyword (`words` tokens, e.g. {"Frame", "Time"}), which must be on
// the keyword's own line: the colon may be glued to the last word or spaced, and the value
// glued to the colon. An empty value is an error, never the next line's first number.
bool KeywordValue(Tokenizer& tokens, const std::vector<std::string_view>& words,
  std::string_view& value, std::string& error)
{
  std::string keyword;
  for (auto w : words)
  {
    keyword += (keyword.empty() ? "" : " ") + std::string(w);
  }
  keyword += ":";
  std::string_view token = tokens.Next();
  const std::size_t line = tokens.LineOfToken();
  auto fail = [&](const std::string& message)
  {
    error = AtLine(line, message);
    return false;
  };
  for (std::size_t w = 0; w + 1 < words.size(); ++w)
  {
    if (token != words[w])
    {
      return fail("expected '" + keyword + "', found " + Quote(token));
    }
    token = tokens.Next();
  }
  const std::string_view last = words.back();
  if (token.substr(0, last.size()) != last)
  {
    return fail("expected '" + keyword + "', found " + Quote(token));
  }
  token.remove_prefix(last.size());
  if (token.empty())
  {
    token = tokens.Next();
    if (tokens.LineOfToken() != line || token.empty() || token[0] != ':')
    {
      return fail("expected '" + keyword + "'");
    }
  }
  if (token[0] != ':')
  {
    return fail("expected '" + keyword + "', found " +
                Quote(std::string(last) + std::string(token)));
  }
  token.remove_prefix(1);
  if (token.empty())
  {
    token = tokens.Next();
    if (tokens.LineOfToken() != line)
    {
      token = std::string_view();
    }
  }
  if (token.empty())
  {
    return fail("'" + keyword + "' has no value on its line");
  }
  value = token;
  return true;
}

bool ParseMotionHeader(Tokenizer& tokens, Document& doc, std::string& error)
{
  std::string_view value;
  if (!KeywordValue(tokens, { "Frames" }, value, error))
  {
    return false;
  }
  double frames = 0;
  if (!ParseNumber(value, frames) || frames < 0 || frames != std::floor(frames))
  {
    error = AtLine(tokens.LineOfToken(), "'Frames:' needs a whole number, found " + Quote(value));
    return false;
  }
  doc.DeclaredFramesText = std::string(value);
  doc.DeclaredFrames =
    frames > 9e18 ? static_cast<long long>(9e18) : static_cast<long long>(frames);
  if (!KeywordValue(tokens, { "Frame", "Time" }, value, error))
  {
    return false;
  }
  if (!ParseNumber(value, doc.FrameTime) || !(doc.FrameTime > 0.0))
  {
    error = AtLine(tokens.LineOfToken(),
      "'Frame Time:' needs a positive number of seconds, found " + Quote(value));
    return false;
  }
  doc.FrameTimeText = std::string(value);
  if (doc.ChannelCount == 0)
  {
    error = AtLine(tokens.LineOfToken(),
      "the hierarchy has no CHANNELS, so there is no motion to read");
    return false;
  }
  return true;
}

// The byte offset and line of every motion row (every line that is not blank) after the
// MOTION header, which ends at `pos` on line `line`.
bool IndexRows(const char* data, std::size_t size, std::size_t pos, std::size_t line,
  Document& doc, std::string& error)
{
  while (pos < size)
  {
    // pos is at a '\n' (or the end of the header line)
    if (data[pos] == '\n')
    {
      ++pos;
      ++line;
    }
    const char* next = static_cast<const char*>(std::memchr(data + pos, '\n', size - pos));
    const std::size_t end = next ? static_cast<std::size_t>(next - data) : size;
    std::size_t first = pos;
    while (first < end && IsSpace(data[first]))
    {
      ++first;
    }
    if (first < end)
    {
      doc.Rows.push_back(pos);
      doc.RowLines.push_back(line);
    }
    pos = end;
  }
  if (doc.Rows.empty())
  {
    error = AtLine(line, "no motion rows follow the MOTION header");
    return false;
  }
  if (doc.DeclaredFrames != static_cast<long long>(doc.Rows.size()))
  {
    std::ostringstream s;
    s << "'Frames: " << doc.DeclaredFramesText << "' but " << doc.Rows.size()
      << " motion rows follow; reading the " << doc.Rows.size() << " rows";
    doc.Warnings.push_back(s.str());
  }
  return true;
}
} // namespace

namespace
{
bool ParseHeaderWith(Tokenizer& tokens, Document& doc, std::string& error, const Limits& limits)
{
  doc = Document();
  if (!ParseHierarchy(tokens, doc, error, limits) || !ParseMotionHeader(tokens, doc, error))
  {
    doc = Document();
    return false;
  }
  return true;
}
} // namespace

bool ParseHeader(const char* data, std::size_t size, Document& doc, std::string& error,
                 const Limits& limits)
{
  Tokenizer tokens(data, size);
  return ParseHeaderWith(tokens, doc, error, limits);
}

bool ParseStructure(const char* data, std::size_t size, Document& doc, std::string& error,
                    const Limits& limits)
{
  Tokenizer tokens(data, size);
  if (!ParseHeaderWith(tokens, doc, error, limits))
  {
    return false;
  }
  const std::size_t headerLine = tokens.LineOfToken();
  tokens.SkipLine();
  if (!IndexRows(data, size, tokens.Position, headerLine, doc, error))
  {
    doc = Document();
    return false;
  }
  return true;
}

namespace
{
// Parses rows [begin, end) into out; returns the index of the first bad row or `end`.
std::size_t ParseRows(const char* data, std::size_t size, const Document& doc, std::size_t begin,
                      std::size_t end, double* out, std::string& error)
{
  const int channels = doc.ChannelCount;
  for (std::size_t r = begin; r < end; ++r)
  {
    const char* p = data + doc.Rows[r];
    const char* stop = data + size;
    double* row = out + r * static_cast<std::size_t>(channels);
    for (int c = 0; c < channels; ++c)
    {
      while (p < stop && IsSpace(*p))
      {
        ++p;
      }
      if (p == stop || *p == '\n')
      {
        std::ostringstream s;
        s << "expected " << channels << " numbers (one per channel), found " << c;
        error = AtLine(doc.RowLines[r], s.str());
        return r;
      }
      const char* tokenStart = p;
      if (*p == '+')
      {
        ++p;
      }
      const auto result = std::from_chars(p, stop, row[c]);
      const char* after = result.ptr;
      if (result.ec != std::errc() || (after < stop && !IsSpace(*after) && *after != '\n') ||
          !std::isfinite(row[c]))
      {
        const char* tokenEnd = tokenStart;
        while (tokenEnd < stop && !IsSpace(*tokenEnd) && *tokenEnd != '\n')
        {
          ++tokenEnd;
        }
        error = AtLine(doc.RowLines[r],
                       "value " + std::to_string(c + 1) + " is " +
                         Quote(std::string_view(tokenStart, tokenEnd - tokenStart)) +
                         ", not a finite number");
        return r;
      }
      p = after;
    }
    while (p < stop && IsSpace(*p))
    {
      ++p;
    }
    if (p < stop && *p != '\n')
    {
      int extra = 0;
      while (p < stop && *p != '\n')
      {
        while (p < stop && IsSpace(*p))
        {
          ++p;
        }
        if (p < stop && *p != '\n')
        {
          ++extra;
          while (p < stop && !IsSpace(*p) && *p != '\n')
          {
            ++p;
          }
        }
      }
      std::ostringstream s;
      s << "expected " << channels << " numbers (one per channel), found " << channels + extra;
      error = AtLine(doc.RowLines[r], s.str());
      return r;
    }
  }
  return end;
}
} // namespace

bool ParseMotion(const char* data, std::size_t size, const Document& doc, double* out, int threads,
                 std::string& error, const std::function<void(double)>& progress)
{
  const std::size_t frames = doc.Frames();
  threads = std::max(1, threads);
  // Blocks keep progress reports coming and bound the work lost to a bad row near the start.
  const std::size_t blockRows = 16384;
  for (std::size_t block = 0; block < frames; block += blockRows)
  {
    const std::size_t blockEnd = std::min(frames, block + blockRows);
    std::vector<std::string> errors(threads);
    std::vector<std::size_t> bad(threads, frames);
    ParallelRanges(blockEnd - block, threads,
                   [&](int range, std::size_t begin, std::size_t end)
                   {
                     const std::size_t r =
                       ParseRows(data, size, doc, block + begin, block + end, out, errors[range]);
                     bad[range] = r < block + end ? r : frames;
                   });
    for (int t = 0; t < threads; ++t)
    {
      if (bad[t] < frames)
      {
        error = errors[t];
        return false;
      }
    }
    if (progress)
    {
      progress(static_cast<double>(blockEnd) / frames);
    }
  }
  return true;
}
} // namespace bvh
} // namespace mocap
