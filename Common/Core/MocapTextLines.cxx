#include "MocapTextLines.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

namespace mocap
{
namespace text
{
std::string_view Trim(std::string_view s)
{
  while (!s.empty() && IsSpace(s.front()))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && IsSpace(s.back()))
  {
    s.remove_suffix(1);
  }
  return s;
}

std::string LowerCase(std::string_view s)
{
  std::string out(s);
  for (char& c : out)
  {
    c = Lower(c);
  }
  return out;
}

bool EqualsNoCase(std::string_view a, std::string_view b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (Lower(a[i]) != Lower(b[i]))
    {
      return false;
    }
  }
  return true;
}

bool StartsWithNoCase(std::string_view s, std::string_view prefix)
{
  return s.size() >= prefix.size() && EqualsNoCase(s.substr(0, prefix.size()), prefix);
}

std::string Quote(std::string_view s)
{
  std::string out = "'";
  for (char c : s.substr(0, 40))
  {
    out += (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
  }
  if (s.size() > 40)
  {
    out += "...";
  }
  return out + "'";
}

std::string Printable(std::string_view s)
{
  static const char* const digits = "0123456789ABCDEF";
  std::string out;
  out.reserve(s.size());
  auto escape = [&](unsigned char c)
  {
    out += "\\x";
    out += digits[c >> 4];
    out += digits[c & 15];
  };
  std::size_t i = 0;
  while (i < s.size())
  {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 32 && c < 127)
    {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlong forms, no surrogates, at most U+10FFFF).
    std::size_t length = c >= 0xC2 && c <= 0xDF ? 2 : (c >= 0xE0 && c <= 0xEF ? 3 : 0);
    length = c >= 0xF0 && c <= 0xF4 ? 4 : length;
    bool ok = length > 0 && i + length <= s.size();
    for (std::size_t k = 1; ok && k < length; ++k)
    {
      ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    }
    if (ok && length >= 3)
    {
      const auto second = static_cast<unsigned char>(s[i + 1]);
      ok = !(c == 0xE0 && second < 0xA0) && !(c == 0xED && second >= 0xA0) &&
        !(c == 0xF0 && second < 0x90) && !(c == 0xF4 && second >= 0x90);
    }
    if (ok)
    {
      out.append(s.substr(i, length));
      i += length;
    }
    else
    {
      escape(c);
      ++i;
    }
  }
  return out;
}

std::string LineText(std::size_t line)
{
  return "line " + std::to_string(line);
}

LineReader::LineReader(const char* data, std::size_t size)
  : Data(data)
  , Size(size)
{
}

bool LineReader::Next(std::string_view& line)
{
  if (this->Pos >= this->Size)
  {
    return false;
  }
  const std::size_t start = this->Pos;
  std::size_t i = start;
  while (i < this->Size && this->Data[i] != '\n' && this->Data[i] != '\r')
  {
    ++i;
  }
  line = std::string_view(this->Data + start, i - start);
  this->LastEndedCRLF = false;
  if (i < this->Size && this->Data[i] == '\r')
  {
    ++i;
    if (i < this->Size && this->Data[i] == '\n')
    {
      ++i;
      this->LastEndedCRLF = true;
    }
  }
  else if (i < this->Size)
  {
    ++i;
  }
  this->Pos = i;
  ++this->Number;
  return true;
}

void SplitTrimmed(std::string_view line, char delimiter, std::vector<std::string_view>& fields)
{
  fields.clear();
  std::size_t start = 0;
  while (true)
  {
    const std::size_t end = line.find(delimiter, start);
    fields.push_back(
      Trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos)
    {
      break;
    }
    start = end + 1;
  }
}

bool SplitFields(std::string_view line, char delimiter, std::vector<std::string>& fields)
{
  fields.clear();
  std::size_t i = 0;
  while (true)
  {
    std::string field;
    while (i < line.size() && IsSpace(line[i]))
    {
      ++i;
    }
    if (delimiter == ',' && i < line.size() && line[i] == '"')
    {
      ++i;
      bool closed = false;
      while (i < line.size())
      {
        if (line[i] == '"')
        {
          if (i + 1 < line.size() && line[i + 1] == '"')
          {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        field += line[i++];
      }
      if (!closed)
      {
        return false;
      }
      while (i < line.size() && line[i] != delimiter)
      {
        ++i; // text after the closing quote is ignored
      }
      fields.push_back(field);
    }
    else
    {
      const std::size_t start = i;
      while (i < line.size() && line[i] != delimiter)
      {
        ++i;
      }
      fields.emplace_back(Trim(line.substr(start, i - start)));
    }
    if (i >= line.size())
    {
      break;
    }
    ++i; // the delimiter
  }
  return true;
}

NumberKind ParseNumber(const char* text, std::size_t size, double& value, NaNSpellings spellings)
{
  std::string_view s = Trim(std::string_view(text, size));
  if (s.empty())
  {
    return NumberKind::Blank;
  }
  std::string_view body = s;
  if (body[0] == '+' || body[0] == '-')
  {
    body.remove_prefix(1);
  }
  if (EqualsNoCase(body, "nan") || (StartsWithNoCase(body, "nan(") && body.back() == ')'))
  {
    return NumberKind::NaN;
  }
  const bool msvc = spellings == NaNSpellings::CAndMSVC;
  if (msvc &&
    (body.find("#QNAN") != std::string_view::npos || body.find("#IND") != std::string_view::npos ||
      body.find("#SNAN") != std::string_view::npos))
  {
    return NumberKind::NaN;
  }
  if (EqualsNoCase(body, "inf") || EqualsNoCase(body, "infinity") ||
    (msvc && body.find("#INF") != std::string_view::npos))
  {
    return NumberKind::Infinite;
  }
  if (s[0] == '+')
  {
    s.remove_prefix(1);
    if (s.empty() || s[0] == '-' || s[0] == '+')
    {
      return NumberKind::Bad;
    }
  }
  // from_chars would accept these spellings; they were handled above or are not numbers
  const char first = s[0] == '-' && s.size() > 1 ? s[1] : s[0];
  if (!((first >= '0' && first <= '9') || first == '.'))
  {
    return NumberKind::Bad;
  }
  double v = 0.0;
  const auto result = std::from_chars(s.data(), s.data() + s.size(), v);
  if (result.ec == std::errc::result_out_of_range)
  {
    // underflow to a subnormal/zero is a number; overflow is not
    const std::string copy(s);
    const double big = std::strtod(copy.c_str(), nullptr);
    if (std::isinf(big))
    {
      return NumberKind::Infinite;
    }
    value = big;
    return NumberKind::Value;
  }
  if (result.ec != std::errc() || result.ptr != s.data() + s.size())
  {
    return NumberKind::Bad;
  }
  if (!std::isfinite(v))
  {
    return NumberKind::Infinite;
  }
  value = v;
  return NumberKind::Value;
}

std::vector<std::string> UniqueNames(std::vector<std::string> labels)
{
  // One pass with a next-suffix counter per label: 65535 equal labels (a hostile ANALOG:USED)
  // cost n log n, not n squared.
  std::set<std::string> taken(labels.begin(), labels.end());
  std::set<std::string> used;
  std::map<std::string, int> nextSuffix;
  for (auto& label : labels)
  {
    if (used.insert(label).second)
    {
      continue;
    }
    int& k = nextSuffix.emplace(label, 2).first->second;
    std::string candidate = label + "_" + std::to_string(k);
    while (taken.count(candidate) || used.count(candidate))
    {
      candidate = label + "_" + std::to_string(++k);
    }
    ++k;
    label = candidate;
    used.insert(label);
  }
  return labels;
}
} // namespace text
} // namespace mocap
