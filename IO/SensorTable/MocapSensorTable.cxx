#include "MocapSensorTable.h"

#include "MocapQuaternion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <string_view>

namespace mocap
{
namespace sensors
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Pi = 3.14159265358979323846;
// Header lines a sensor table may have before its column row; more is not a sensor table.
constexpr std::size_t MaxHeaderLines = 1000;

using text::EqualsNoCase;
using text::LineReader;
using text::LowerCase;
using text::Quote;
using text::SplitFields;
using text::Trim;

// "line N", for messages
std::string At(std::size_t line)
{
  return text::LineText(line);
}

// Rows shorter than the column row: padded with empty fields and counted; the padding stays
// bounded by what the file really holds, or a crafted file could make us allocate without limit.
struct ShortRows
{
  std::size_t Count = 0;
  std::size_t Padded = 0;
  std::size_t First = 0; // line of the first

  // Pad `fields` to `columns`; false when the padding outgrows a file of `size` bytes.
  bool Pad(std::vector<std::string>& fields, std::size_t columns, std::size_t line,
    std::size_t size)
  {
    if (fields.size() >= columns)
    {
      return true;
    }
    if (this->Count++ == 0)
    {
      this->First = line;
    }
    this->Padded += columns - fields.size();
    if (this->Padded > size + columns)
    {
      return false;
    }
    fields.resize(columns);
    return true;
  }
};

// What one column of a sensor table holds.
enum Component : int
{
  PX = 0,
  PY,
  PZ,
  QW,
  QX,
  QY,
  QZ,
  RX,
  RY,
  RZ,
  ComponentCount
};

int ComponentOf(std::string_view suffix)
{
  static const char* names[] = { "x", "y", "z", "qw", "qx", "qy", "qz", "rx", "ry", "rz" };
  for (int c = 0; c < ComponentCount; ++c)
  {
    if (EqualsNoCase(suffix, names[c]))
    {
      return c;
    }
  }
  return -1;
}

// The unit quaternion of `v` (w, x, y, z) into `q`; false (and `problem`) for one of no length.
// A quaternion within 1e-12 of unit length is kept as written, not divided by its norm: the
// last bit would change, and a table written from a take would not read back to the same
// numbers (CSV to CSV must be byte-identical). `unnormalized` counts those off by over 0.001.
bool UnitQuaternion(const double* v, double* q, std::size_t& unnormalized, std::string& problem)
{
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
  if (!(norm > 1e-9) || !std::isfinite(norm))
  {
    problem = "the quaternion has no length and gives no orientation";
    return false;
  }
  unnormalized += std::abs(norm - 1.0) > 1e-3 ? 1 : 0;
  const double divisor = std::abs(norm - 1.0) <= 1e-12 ? 1.0 : norm;
  for (int i = 0; i < 4; ++i)
  {
    q[i] = v[i] / divisor;
  }
  return true;
}

// The values of one sample, gathered from its columns; then checked and stored.
struct SampleStore
{
  Table* T = nullptr;
  std::size_t PartialSamples = 0;
  std::size_t UnnormalizedSamples = 0;
  bool Euler = false;
  char Sequence[3] = { 'X', 'Y', 'Z' };
  bool Intrinsic = true;
  double AngleScale = 1.0;

  // `v` holds ComponentCount values, NaN where missing; `present` counts those required.
  bool Store(double* v, std::string& error)
  {
    const bool pos = this->T->HasPosition;
    const bool ori = this->T->HasOrientation;
    int needed = 0, have = 0;
    auto count = [&](int from, int to) {
      for (int c = from; c < to; ++c)
      {
        ++needed;
        have += std::isnan(v[c]) ? 0 : 1;
      }
    };
    if (pos)
    {
      count(PX, PZ + 1);
    }
    if (ori)
    {
      this->Euler ? count(RX, RZ + 1) : count(QW, QZ + 1);
    }
    double q[4] = { NaN, NaN, NaN, NaN };
    const bool measured = have == needed;
    if (!measured && have > 0)
    {
      ++this->PartialSamples;
    }
    if (measured && ori)
    {
      if (this->Euler)
      {
        const double byAxis[3] = { v[RX], v[RY], v[RZ] };
        double angles[3];
        for (int i = 0; i < 3; ++i)
        {
          angles[i] = byAxis[this->Sequence[i] - 'X'] * this->AngleScale;
        }
        EulerToQuaternion(this->Sequence, this->Intrinsic, angles, q);
      }
      else
      {
        if (!UnitQuaternion(v + QW, q, this->UnnormalizedSamples, error))
        {
          return false;
        }
      }
    }
    if (pos)
    {
      for (int c = PX; c <= PZ; ++c)
      {
        this->T->Positions.push_back(measured ? v[c] : NaN);
      }
    }
    if (ori)
    {
      this->T->Orientations.insert(this->T->Orientations.end(), q, q + 4);
    }
    this->T->Valid.push_back(measured ? 1 : 0);
    return true;
  }
};

// Shared after-parse checks: a frame rate (stated or from the times), times in order.
bool FinishTimes(Table& t, bool rateStated, const std::vector<std::size_t>& rowLines,
  std::string& error, std::vector<std::string>& warnings)
{
  const std::size_t F = t.Frames();
  for (std::size_t f = 1; f < F; ++f)
  {
    if (t.Times[f] < t.Times[f - 1])
    {
      warnings.push_back(At(rowLines[f]) + ": the time is earlier than the row before");
      break;
    }
  }
  if (!rateStated)
  {
    const double span = F > 1 ? t.Times[F - 1] - t.Times[0] : 0.0;
    if (!(span > 0.0))
    {
      error = "the file states no frame rate and its times do not give one";
      return false;
    }
    t.FrameRate = static_cast<double>(F - 1) / span;
    char text[64];
    const auto r = std::to_chars(text, text + sizeof(text), t.FrameRate);
    warnings.push_back("no frame rate line; using " + std::string(text, r.ptr) +
      " Hz from the rows' times");
  }
  for (std::size_t f = 1; f < F; ++f)
  {
    const double expected = t.Times[0] + static_cast<double>(f) / t.FrameRate;
    if (std::abs(t.Times[f] - expected) > 0.5 / t.FrameRate)
    {
      warnings.push_back(At(rowLines[f]) + ": the time is off the frame-rate grid");
      break;
    }
  }
  return true;
}

std::string Number(double value, int digits)
{
  char buffer[400];
  const auto r = digits < 0
    ? std::to_chars(buffer, buffer + sizeof(buffer), value)
    : std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, digits);
  std::string out(buffer, r.ptr);
  if (digits > 0 && (out == std::string("-0.") + std::string(digits, '0')))
  {
    out.erase(0, 1); // no negative zero in the text
  }
  return out;
}
} // namespace

NumberKind ParseNumber(const char* chars, std::size_t size, double& value)
{
  return text::ParseNumber(chars, size, value, text::NaNSpellings::C);
}

void EulerToQuaternion(
  const char sequence[3], bool intrinsic, const double angles[3], double wxyz[4])
{
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  auto axis = [](char c) {
    return c == 'X' ? Eigen::Vector3d::UnitX()
                    : (c == 'Y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ());
  };
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Quaterniond r(Eigen::AngleAxisd(angles[i], axis(sequence[i])));
    q = intrinsic ? q * r : r * q;
  }
  q.normalize();
  QuaternionToWXYZ(q, wxyz);
}

namespace
{
// The state of one sensor-table parse, read section by section: the header lines, the
// Orientation line, the column row, the rows, the checks at the end. Each section returns
// false after Fail(), which leaves the table empty.
class SensorTableParser : public text::TableParse<Table>
{
public:
  SensorTableParser(const char* data, std::size_t size, Table& table, std::string& error,
    std::vector<std::string>& warnings)
    : TableParse(data, size, table, error, warnings)
  {
    this->Store.T = &table;
  }

  bool HeaderLines();
  bool OrientationLine();
  bool ColumnRow();
  bool Rows(const std::function<void(double)>& progress);
  bool Finish();

private:
  char Delimiter = 0;
  std::vector<std::string> Fields;
  bool RateStated = false, UnitsStated = false, SawMagic = false;
  std::string OrientationSpec;
  std::size_t OrientationLineNumber = 0, HeaderLineCount = 0;
  SampleStore Store;

  std::size_t ColumnLine = 0, Columns = 0, FrameColumn = 0, TimeColumn = 0;
  std::vector<std::pair<int, int>> ColumnRole; // column -> (sensor, component); -1 frame/time
  std::vector<std::size_t> RowLines;
  std::size_t LongRows = 0, FirstLong = 0;
  ShortRows Short;
};

bool SensorTableParser::HeaderLines()
{
  // header lines, up to the column row
  std::string_view line;
  std::vector<std::string>& fields = this->Fields;
  while (true)
  {
    if (!this->Lines.Next(line))
    {
      return this->Fail(At(this->Lines.Line()) +
                        ": the file ends before the column row (frame,time,...)");
    }
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#')
    {
      continue;
    }
    if (!this->Delimiter)
    {
      this->Delimiter = trimmed.find('\t') != std::string_view::npos ? '\t' : ',';
    }
    if (!SplitFields(line, this->Delimiter, this->Fields))
    {
      return this->Fail(At(this->Lines.Line()) + ": a quoted field has no closing quote");
    }
    const std::string key = LowerCase(fields[0]);
    if (key == "frame" || key == "time")
    {
      break;
    }
    if (++this->HeaderLineCount > MaxHeaderLines)
    {
      return this->Fail(At(this->Lines.Line()) + ": no column row (frame,time,...) in the first " +
        std::to_string(MaxHeaderLines) + " header lines");
    }
    const bool keyLike = !fields[0].empty() &&
      std::all_of(fields[0].begin(), fields[0].end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
          c == '_' || c == ' ' || c == '-' || c == '.';
      }) &&
      !(fields[0][0] >= '0' && fields[0][0] <= '9');
    if (!keyLike)
    {
      return this->Fail(At(this->Lines.Line()) +
                        ": not a sensor table (expected a header line such as " +
                        "MocapSensorTable,1 or FrameRate,120, found " + Quote(line) + ")");
    }
    if (!this->SawMagic && this->HeaderLineCount == 1 && key != "mocapsensortable")
    {
      this->Warnings.push_back(At(this->Lines.Line()) +
                               ": the table does not start with MocapSensorTable,1");
    }
    const std::string value = fields.size() > 1 ? fields[1] : std::string();
    if (key == "mocapsensortable")
    {
      this->SawMagic = true;
      double version = 0.0;
      if (ParseNumber(value.data(), value.size(), version) != NumberKind::Value ||
        version < 1.0)
      {
        return this->Fail(At(this->Lines.Line()) + ": MocapSensorTable version " + Quote(value) +
          " is not a version number");
      }
      if (version > 1.0)
      {
        this->Warnings.push_back(At(this->Lines.Line()) + ": sensor table version " + value +
          " is newer than 1; reading it as version 1");
      }
    }
    else if (key == "framerate")
    {
      if (ParseNumber(value.data(), value.size(), this->Out.FrameRate) != NumberKind::Value ||
        !(this->Out.FrameRate > 0.0))
      {
        return this->Fail(At(this->Lines.Line()) + ": FrameRate " + Quote(value) +
          " is not a positive finite number");
      }
      this->RateStated = true;
    }
    else if (key == "units")
    {
      this->Out.Units = value;
      this->UnitsStated = true;
    }
    else if (key == "upaxis")
    {
      // An axis with an optional sign: "-Z" (a C3D's Y_SCREEN) is a direction the take keeps.
      std::string axis = LowerCase(value);
      const bool negative = !axis.empty() && axis[0] == '-';
      if (!axis.empty() && (axis[0] == '-' || axis[0] == '+'))
      {
        axis.erase(0, 1);
      }
      if (axis != "x" && axis != "y" && axis != "z")
      {
        return this->Fail(At(this->Lines.Line()) + ": UpAxis " + Quote(value) +
                          " is not X, Y or Z (optionally signed, as -Z)");
      }
      this->Out.UpAxis =
        std::string(negative ? "-" : "") + std::string(1, static_cast<char>(axis[0] - 32));
    }
    else if (key == "orientation")
    {
      this->OrientationLineNumber = this->Lines.Line();
      std::string spec;
      for (std::size_t i = 1; i < fields.size(); ++i)
      {
        if (!fields[i].empty())
        {
          spec += (spec.empty() ? "" : " ") + LowerCase(fields[i]);
        }
      }
      this->OrientationSpec = spec;
    }
    else
    {
      std::string joined;
      for (std::size_t i = 1; i < fields.size(); ++i)
      {
        joined += (i > 1 ? ", " : "") + fields[i];
      }
      this->Out.Metadata.emplace_back(fields[0], joined);
    }
  }

  return true;
}

bool SensorTableParser::OrientationLine()
{
  // the Orientation line: "quaternion" or "euler <XYZ order> <intrinsic|extrinsic> <deg|rad>"
  if (!this->OrientationSpec.empty())
  {
    std::vector<std::string> words;
    std::size_t start = 0;
    while (start < this->OrientationSpec.size())
    {
      std::size_t space = this->OrientationSpec.find(' ', start);
      if (space == std::string::npos)
      {
        space = this->OrientationSpec.size();
      }
      words.push_back(this->OrientationSpec.substr(start, space - start));
      start = space + 1;
    }
    if (words[0] == "quaternion" && words.size() == 1)
    {
      this->Out.OrientationConvention = "quaternion";
    }
    else if (words[0] == "euler" && words.size() == 4 && words[1].size() == 3 &&
      (words[2] == "intrinsic" || words[2] == "extrinsic") &&
      (words[3] == "deg" || words[3] == "rad"))
    {
      for (int i = 0; i < 3; ++i)
      {
        const char c = static_cast<char>(words[1][i] - 32);
        if (c != 'X' && c != 'Y' && c != 'Z')
        {
          return this->Fail(At(this->OrientationLineNumber) + ": the Euler sequence " +
                            Quote(words[1]) + " is not made of X, Y and Z");
        }
        this->Store.Sequence[i] = c;
      }
      if (this->Store.Sequence[0] == this->Store.Sequence[1] ||
          this->Store.Sequence[1] == this->Store.Sequence[2] ||
          this->Store.Sequence[0] == this->Store.Sequence[2])
      {
        return this->Fail(At(this->OrientationLineNumber) + ": the Euler sequence " +
                          Quote(words[1]) +
                          " must name each of X, Y and Z once (columns rx, ry, rz)");
      }
      this->Store.Euler = true;
      this->Store.Intrinsic = words[2] == "intrinsic";
      this->Store.AngleScale = words[3] == "deg" ? Pi / 180.0 : 1.0;
      this->Out.OrientationConvention = this->OrientationSpec;
    }
    else
    {
      return this->Fail(
        At(this->OrientationLineNumber) + ": Orientation " + Quote(this->OrientationSpec) +
        " is not 'quaternion' nor 'euler,<sequence>,<intrinsic|extrinsic>,<deg|rad>'");
    }
  }

  return true;
}

bool SensorTableParser::ColumnRow()
{
  // the column row
  this->ColumnLine = this->Lines.Line();
  const std::size_t columns = this->Fields.size();
  this->Columns = columns;
  this->FrameColumn = columns;
  this->TimeColumn = columns;
  // column -> (sensor, component); -1 for frame/time
  this->ColumnRole.assign(columns, { -1, -1 });
  std::map<std::string, int> sensorIndex;
  std::vector<int> sensorMask;
  for (std::size_t c = 0; c < columns; ++c)
  {
    const std::string& name = this->Fields[c];
    const std::string lower = LowerCase(name);
    if (lower == "frame" && this->FrameColumn == columns && c == 0)
    {
      this->FrameColumn = c;
      continue;
    }
    if (lower == "time" && this->TimeColumn == columns)
    {
      this->TimeColumn = c;
      continue;
    }
    const std::size_t dot = name.rfind('.');
    const int component = dot == std::string::npos || dot == 0
      ? -1
      : ComponentOf(std::string_view(name).substr(dot + 1));
    if (component < 0)
    {
      return this->Fail(At(this->ColumnLine) + ", column " + std::to_string(c + 1) + ": " +
                        Quote(name) + " is not <sensor>.x|y|z|qw|qx|qy|qz|rx|ry|rz");
    }
    const std::string sensor = name.substr(0, dot);
    auto found = sensorIndex.find(sensor);
    if (found == sensorIndex.end())
    {
      found = sensorIndex.emplace(sensor, static_cast<int>(this->Out.SensorNames.size())).first;
      this->Out.SensorNames.push_back(sensor);
      sensorMask.push_back(0);
    }
    if (sensorMask[found->second] & (1 << component))
    {
      return this->Fail(At(this->ColumnLine) + ", column " + std::to_string(c + 1) + ": " +
                        Quote(name) + " appears twice");
    }
    sensorMask[found->second] |= 1 << component;
    this->ColumnRole[c] = { found->second, component };
  }
  if (this->TimeColumn == columns)
  {
    return this->Fail(At(this->ColumnLine) + ": the column row has no time column");
  }
  if (this->Out.SensorNames.empty())
  {
    return this->Fail(At(this->ColumnLine) + ": the column row names no sensor columns");
  }
  const int positionBits = 0x7, quaternionBits = 0x78, eulerBits = 0x380;
  const int mask = sensorMask[0];
  for (std::size_t s = 0; s < sensorMask.size(); ++s)
  {
    if (sensorMask[s] != mask)
    {
      return this->Fail(At(this->ColumnLine) + ": sensor " + Quote(this->Out.SensorNames[s]) +
        " has other columns than sensor " + Quote(this->Out.SensorNames[0]) +
        " (every sensor needs the same set)");
    }
  }
  const int pos = mask & positionBits, quat = mask & quaternionBits, euler = mask & eulerBits;
  if ((pos && pos != positionBits) || (quat && quat != quaternionBits) ||
    (euler && euler != eulerBits) || (quat && euler))
  {
    return this->Fail(At(this->ColumnLine) +
                      ": each sensor needs all of x, y, z, and either all of " +
                      "qw, qx, qy, qz or all of rx, ry, rz");
  }
  this->Out.HasPosition = pos != 0;
  this->Out.HasOrientation = quat || euler;
  if (euler && !this->Store.Euler)
  {
    return this->Fail(At(this->ColumnLine) +
                      ": Euler columns (rx, ry, rz) need an Orientation line " +
                      "stating their sequence and units, e.g. Orientation,euler,ZXY,intrinsic,deg");
  }
  if (quat && this->Store.Euler)
  {
    return this->Fail(At(this->ColumnLine) + ": quaternion columns, but the Orientation line (" +
      At(this->OrientationLineNumber) + ") says Euler angles");
  }
  if (quat)
  {
    this->Out.OrientationConvention = "quaternion";
  }
  if (!this->UnitsStated && this->Out.HasPosition)
  {
    this->Warnings.push_back("no Units line; the positions' length unit is unknown");
  }

  return true;
}

bool SensorTableParser::Rows(const std::function<void(double)>& progress)
{
  // the rows
  const std::size_t S = this->Out.Sensors();
  const std::size_t columns = this->Columns;
  std::vector<double> values(S * ComponentCount);
  std::vector<std::string>& fields = this->Fields;
  std::string_view line;
  text::RowProgress rowProgress(this->Lines, progress);
  while (this->Lines.Next(line))
  {
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#')
    {
      continue;
    }
    const std::size_t lineNumber = this->Lines.Line();
    if (!SplitFields(line, this->Delimiter, fields))
    {
      return this->Fail(At(lineNumber) + ": a quoted field has no closing quote");
    }
    while (fields.size() > columns && fields.back().empty())
    {
      fields.pop_back();
    }
    if (fields.size() > columns)
    {
      if (this->LongRows++ == 0)
      {
        this->FirstLong = lineNumber;
      }
      fields.resize(columns);
    }
    if (!this->Short.Pad(fields, columns, lineNumber, this->Size))
    {
      return this->Fail(At(lineNumber) + ": too many rows shorter than the column row");
    }
    std::fill(values.begin(), values.end(), NaN);
    double time = 0.0, frame = 0.0;
    const NumberKind timeKind =
      ParseNumber(fields[this->TimeColumn].data(), fields[this->TimeColumn].size(), time);
    if (timeKind != NumberKind::Value)
    {
      return this->Fail(At(lineNumber) + ": the time " + Quote(fields[this->TimeColumn]) +
        " is not a finite number");
    }
    if (this->FrameColumn < columns)
    {
      if (ParseNumber(fields[this->FrameColumn].data(), fields[this->FrameColumn].size(), frame) !=
        NumberKind::Value)
      {
        return this->Fail(At(lineNumber) + ": the frame " + Quote(fields[this->FrameColumn]) +
          " is not a number");
      }
      this->Out.FrameNumbers.push_back(frame);
    }
    for (std::size_t c = 0; c < columns; ++c)
    {
      if (this->ColumnRole[c].first < 0)
      {
        continue;
      }
      double v = 0.0;
      const NumberKind kind = ParseNumber(fields[c].data(), fields[c].size(), v);
      if (kind == NumberKind::Bad || kind == NumberKind::Infinite)
      {
        return this->Fail(At(lineNumber) + ", column " + std::to_string(c + 1) + ": " +
          Quote(fields[c]) + (kind == NumberKind::Bad ? " is not a number" : " is infinite"));
      }
      if (kind == NumberKind::Value)
      {
        values[this->ColumnRole[c].first * ComponentCount + this->ColumnRole[c].second] = v;
      }
    }
    this->Out.Times.push_back(time);
    this->RowLines.push_back(lineNumber);
    for (std::size_t s = 0; s < S; ++s)
    {
      std::string why;
      if (!this->Store.Store(values.data() + s * ComponentCount, why))
      {
        return this->Fail(At(lineNumber) + ", sensor " + Quote(this->Out.SensorNames[s]) + ": " +
                          why);
      }
    }
    rowProgress.Row();
  }
  return true;
}

bool SensorTableParser::Finish()
{
  if (this->Out.Frames() == 0)
  {
    return this->Fail(At(this->Lines.Line()) + ": the table has a column row but no data rows");
  }
  if (this->Short.Count)
  {
    this->Warnings.push_back(std::to_string(this->Short.Count) +
                             " rows have fewer fields than the " + "column row (first: line " +
                             std::to_string(this->Short.First) +
                             "); their missing fields are missing");
  }
  if (this->LongRows)
  {
    this->Warnings.push_back(std::to_string(this->LongRows) +
                             " rows have more fields than the column " + "row (first: line " +
                             std::to_string(this->FirstLong) + "); the extra fields are ignored");
  }
  if (this->Store.PartialSamples)
  {
    this->Warnings.push_back(std::to_string(this->Store.PartialSamples) +
                             " samples have some but not all " +
                             "of their values; each is read as missing");
  }
  if (this->Store.UnnormalizedSamples)
  {
    this->Warnings.push_back(std::to_string(this->Store.UnnormalizedSamples) +
                             " quaternions are not of " +
                             "unit length (by more than 0.001); they were normalized");
  }
  if (!FinishTimes(this->Out, this->RateStated, this->RowLines, this->Error, this->Warnings))
  {
    this->Out = Table();
    return false;
  }
  return true;
}
} // namespace

bool ParseSensorTable(const char* data, std::size_t size, Table& table, std::string& error,
  std::vector<std::string>& warnings, const std::function<void(double)>& progress)
{
  SensorTableParser parser(data, size, table, error, warnings);
  if (!data || size == 0)
  {
    return parser.Fail("the file is empty");
  }
  if (!parser.HeaderLines() || !parser.OrientationLine() || !parser.ColumnRow() ||
    !parser.Rows(progress) || !parser.Finish())
  {
    return false;
  }
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

namespace
{
// What the header of an OpenSim storage file says, up to its endheader line.
struct StoHeader
{
  std::string DataType; // lower case
  bool RateStated = false;
  double DeclaredRows = -1.0;
  std::string DeclaredRowsText;
};

// The header lines up to endheader; `table` gets FrameRate, Units and Metadata.
bool ReadStoHeader(LineReader& lines, Table& table, StoHeader& h, std::string& error)
{
  std::string_view line;
  while (lines.Next(line))
  {
    const std::string_view t = Trim(line);
    if (EqualsNoCase(t, "endheader"))
    {
      return true;
    }
    if (lines.Line() > MaxHeaderLines)
    {
      break;
    }
    if (t.empty())
    {
      continue;
    }
    std::size_t split = t.find('=');
    if (split == std::string_view::npos)
    {
      split = t.find_first_of(" \t");
    }
    const std::string key(Trim(t.substr(0, split)));
    const std::string value(
      split == std::string_view::npos ? std::string_view() : Trim(t.substr(split + 1)));
    const std::string lower = LowerCase(key);
    for (char c : key)
    {
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
      {
        error = At(lines.Line()) + ": not an OpenSim storage file (binary data in the header)";
        return false;
      }
    }
    if (lower == "datarate")
    {
      if (ParseNumber(value.data(), value.size(), table.FrameRate) != NumberKind::Value ||
        !(table.FrameRate > 0.0))
      {
        error = At(lines.Line()) + ": DataRate " + Quote(value) +
          " is not a positive finite number";
        return false;
      }
      h.RateStated = true;
    }
    else if (lower == "datatype")
    {
      h.DataType = LowerCase(value);
    }
    else if (lower == "units")
    {
      table.Units = value;
    }
    else if (lower == "nrows" || lower == "datarows")
    {
      double v = 0.0;
      if (ParseNumber(value.data(), value.size(), v) == NumberKind::Value)
      {
        h.DeclaredRows = v;
        h.DeclaredRowsText = value;
      }
    }
    table.Metadata.emplace_back(key, value);
  }
  error = At(lines.Line()) + ": not an OpenSim storage file (no endheader line in the first " +
    std::to_string(MaxHeaderLines) + " lines)";
  return false;
}

// One cell "w,x,y,z" (or "x,y,z") of `width` numbers into `v`; `present` counts the numbers
// that are not NaN. An empty cell or one NaN is a whole missing sample. On failure `problem`
// says what is wrong with the cell.
bool ParseStoCell(const std::string& cell, int width, double* v, int& present,
  std::string& problem)
{
  present = 0;
  std::fill(v, v + 4, NaN);
  double single = 0.0;
  const NumberKind whole = ParseNumber(cell.data(), cell.size(), single);
  if (cell.find(',') == std::string::npos &&
    (whole == NumberKind::Blank || whole == NumberKind::NaN))
  {
    return true;
  }
  int n = 0;
  std::size_t start = 0;
  while (true)
  {
    const std::size_t comma = cell.find(',', start);
    const std::string_view part = std::string_view(cell).substr(
      start, comma == std::string::npos ? std::string::npos : comma - start);
    if (n >= width)
    {
      problem = Quote(cell) + " has more than " + std::to_string(width) + " numbers";
      return false;
    }
    const NumberKind kind = ParseNumber(part.data(), part.size(), v[n]);
    if (kind == NumberKind::Bad || kind == NumberKind::Infinite || kind == NumberKind::Blank)
    {
      problem = Quote(part) + " in " + Quote(cell) +
        (kind == NumberKind::Infinite ? " is infinite" : " is not a number");
      return false;
    }
    if (kind == NumberKind::NaN)
    {
      v[n] = NaN;
    }
    else
    {
      ++present;
    }
    ++n;
    if (comma == std::string::npos)
    {
      break;
    }
    start = comma + 1;
  }
  if (n != width)
  {
    problem = Quote(cell) + " holds " + std::to_string(n) + " numbers, not " +
      std::to_string(width);
    return false;
  }
  return true;
}

// Append one sample of `width` values (a quaternion, normalized, or a 3-vector) to `table`.
bool StoreStoSample(Table& table, int width, const double* v, bool measured,
  std::size_t& unnormalized, std::string& problem)
{
  if (width == 4)
  {
    double q[4] = { NaN, NaN, NaN, NaN };
    if (measured && !UnitQuaternion(v, q, unnormalized, problem))
    {
      return false;
    }
    table.Orientations.insert(table.Orientations.end(), q, q + 4);
  }
  else
  {
    for (int i = 0; i < 3; ++i)
    {
      table.Positions.push_back(measured ? v[i] : NaN);
    }
  }
  table.Valid.push_back(measured ? 1 : 0);
  return true;
}
// How the rows of a storage file split into cells, and how many numbers a cell holds.
struct StoLayout
{
  char Delimiter = '\t'; // or ' ': any run of spaces
  int Width = 0;         // 4: quaternions, 3: 3-vectors, 0: not known yet (no DataType line)
  std::size_t Columns = 0;

  void Split(std::string_view line, std::vector<std::string>& out) const
  {
    out.clear();
    if (this->Delimiter == '\t')
    {
      SplitFields(line, '\t', out);
      return;
    }
    text::AppendWords(line, out);
  }
};

// The cell width a DataType names (0 when the header has none).
bool StoWidthOfDataType(const std::string& dataType, int& width, std::string& error)
{
  width = 0;
  if (dataType == "quaternion" || dataType == "simtk::quaternion_<double>")
  {
    width = 4;
  }
  else if (dataType == "vec3" || dataType == "simtk::vec3")
  {
    width = 3;
  }
  else if (!dataType.empty())
  {
    error = "DataType " + Quote(dataType) + ": this reader reads tables of quaternions " +
      "(DataType=Quaternion) or of 3-vectors (DataType=Vec3)";
    return false;
  }
  return true;
}

// The first non-blank line after endheader: "time" and the sensor names into `table`.
bool ReadStoColumnRow(LineReader& lines, const StoHeader& header, Table& table, StoLayout& layout,
  std::string& error)
{
  std::string_view line;
  std::size_t columnLine = 0;
  while (lines.Next(line))
  {
    if (!Trim(line).empty())
    {
      columnLine = lines.Line();
      break;
    }
  }
  if (!columnLine)
  {
    error = At(lines.Line()) + ": the file ends after endheader, before the column row";
    return false;
  }
  layout.Delimiter = line.find('\t') != std::string_view::npos ? '\t' : ' ';
  std::vector<std::string> names;
  layout.Split(line, names);
  while (!names.empty() && names.back().empty())
  {
    names.pop_back();
  }
  if (names.empty() || !EqualsNoCase(names[0], "time"))
  {
    error = At(columnLine) + ": the first column is not 'time' (found " + Quote(line) + ")";
    return false;
  }
  if (names.size() < 2)
  {
    error = At(columnLine) + ": the table has no columns after time";
    return false;
  }
  for (std::size_t c = 1; c < names.size(); ++c)
  {
    if (names[c].empty())
    {
      error = At(columnLine) + ", column " + std::to_string(c + 1) + ": no name";
      return false;
    }
    table.SensorNames.push_back(names[c]);
  }
  layout.Columns = table.Sensors() + 1;
  return StoWidthOfDataType(header.DataType, layout.Width, error);
}

// Without a DataType line the first row's first non-blank cell says what the cells are.
bool StoWidthOfFirstRow(const std::vector<std::string>& fields, std::size_t lineNumber,
  StoLayout& layout, std::string& error)
{
  for (std::size_t c = 1; c < layout.Columns && layout.Width == 0; ++c)
  {
    if (!fields[c].empty())
    {
      layout.Width = static_cast<int>(std::count(fields[c].begin(), fields[c].end(), ',')) + 1;
    }
  }
  if (layout.Width != 3 && layout.Width != 4)
  {
    error = At(lineNumber) + ": the cells are not quaternions w,x,y,z nor 3-vectors " +
      "(no DataType line, and the first cell holds " + std::to_string(layout.Width) + " numbers)";
    return false;
  }
  return true;
}

// What the rows leave to say once they are read.
struct StoRowsRead
{
  std::vector<std::size_t> RowLines;
  std::size_t Unnormalized = 0;
  ShortRows Short;
};

// The data rows after the column row.
bool ReadStoRows(LineReader& lines, std::size_t size, StoLayout& layout, Table& table,
  StoRowsRead& read, std::string& error, const std::function<void(double)>& progress)
{
  std::string_view line;
  std::vector<std::string> fields;
  text::RowProgress rowProgress(lines, progress);
  const std::size_t columns = layout.Columns;
  while (lines.Next(line))
  {
    if (Trim(line).empty())
    {
      continue;
    }
    const std::size_t lineNumber = lines.Line();
    layout.Split(line, fields);
    while (fields.size() > columns && fields.back().empty())
    {
      fields.pop_back();
    }
    if (fields.size() > columns)
    {
      error = At(lineNumber) + ": " + std::to_string(fields.size()) + " fields for " +
        std::to_string(columns) + " columns";
      return false;
    }
    if (!read.Short.Pad(fields, columns, lineNumber, size))
    {
      error = At(lineNumber) + ": too many rows shorter than the column row";
      return false;
    }
    double time = 0.0;
    if (ParseNumber(fields[0].data(), fields[0].size(), time) != NumberKind::Value)
    {
      error = At(lineNumber) + ": the time " + Quote(fields[0]) + " is not a finite number";
      return false;
    }
    if (layout.Width == 0 && !StoWidthOfFirstRow(fields, lineNumber, layout, error))
    {
      return false;
    }
    if (table.Times.empty())
    {
      table.HasOrientation = layout.Width == 4;
      table.HasPosition = layout.Width == 3;
      table.OrientationConvention = layout.Width == 4 ? "quaternion" : "";
    }
    table.Times.push_back(time);
    read.RowLines.push_back(lineNumber);
    for (std::size_t c = 1; c < columns; ++c)
    {
      double v[4];
      int present = 0;
      std::string problem;
      if (!ParseStoCell(fields[c], layout.Width, v, present, problem) ||
        !StoreStoSample(table, layout.Width, v, present == layout.Width, read.Unnormalized,
          problem))
      {
        error = At(lineNumber) + ", column " + std::to_string(c + 1) + ": " + problem;
        return false;
      }
    }
    rowProgress.Row();
  }
  if (table.Frames() == 0)
  {
    error = At(lines.Line()) + ": the table has a column row but no data rows";
    return false;
  }
  return true;
}

// The warnings a storage file's rows deserve once they are all read.
void StoRowWarnings(const StoHeader& header, const Table& table, const StoRowsRead& read,
  std::vector<std::string>& warnings)
{
  if (read.Short.Count)
  {
    warnings.push_back(std::to_string(read.Short.Count) + " rows have fewer cells than the " +
      "column row (first: line " + std::to_string(read.Short.First) +
      "); their missing cells are missing");
  }
  if (read.Unnormalized)
  {
    warnings.push_back(std::to_string(read.Unnormalized) + " quaternions are not of unit " +
      "length (by more than 0.001); they were normalized");
  }
  if (header.DeclaredRows >= 0.0 &&
    header.DeclaredRows != static_cast<double>(table.Frames()))
  {
    warnings.push_back("the header declares " + header.DeclaredRowsText + " rows but the file " +
      "has " + std::to_string(table.Frames()) + "; reading the rows");
  }
}
} // namespace

bool ParseOpenSimSTO(const char* data, std::size_t size, Table& table, std::string& error,
  std::vector<std::string>& warnings, const std::function<void(double)>& progress)
{
  table = Table();
  if (!data || size == 0)
  {
    error = "the file is empty";
    return false;
  }
  LineReader lines(data, size);
  StoHeader header;
  StoLayout layout;
  StoRowsRead read;
  if (!ReadStoHeader(lines, table, header, error) ||
    !ReadStoColumnRow(lines, header, table, layout, error) ||
    !ReadStoRows(lines, size, layout, table, read, error, progress))
  {
    table = Table();
    return false;
  }
  StoRowWarnings(header, table, read, warnings);
  if (!FinishTimes(table, header.RateStated, read.RowLines, error, warnings))
  {
    table = Table();
    return false;
  }
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

std::string FormatSensorTable(const Table& t, const FormatOptions& options, std::string& error)
{
  const std::size_t F = t.Frames(), S = t.Sensors();
  if (S == 0 || F == 0 || t.Valid.size() != F * S ||
    (t.HasPosition && t.Positions.size() != F * S * 3) ||
    (t.HasOrientation && t.Orientations.size() != F * S * 4) ||
    (!t.FrameNumbers.empty() && t.FrameNumbers.size() != F) ||
    (!t.HasPosition && !t.HasOrientation))
  {
    error = "the table's arrays do not match its frames and sensors";
    return std::string();
  }
  if (!(t.FrameRate > 0.0) || !std::isfinite(t.FrameRate))
  {
    error = "the frame rate is not a positive number";
    return std::string();
  }
  const char d = options.Delimiter;
  auto field = [d](const std::string& text) {
    if (text.find_first_of(std::string("\"\r\n") + d) == std::string::npos)
    {
      return text;
    }
    std::string quoted = "\"";
    for (char c : text)
    {
      quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
  };
  for (const auto& name : t.SensorNames)
  {
    if (name.empty() || name.find_first_of("\r\n\t") != std::string::npos ||
      Trim(name).size() != name.size())
    {
      error = "the sensor name " + Quote(name) + " cannot be written";
      return std::string();
    }
  }
  // A reader reads at most MaxHeaderLines lines before the column row: a longer header would be
  // written and then refused (found by fuzzing the round trip).
  const std::size_t headerLines =
    3 + (t.HasPosition ? 1 : 0) + (t.HasOrientation ? 1 : 0) + t.Metadata.size();
  if (headerLines > MaxHeaderLines)
  {
    error = "the table would have " + std::to_string(headerLines) +
      " header lines; a sensor table has at most " + std::to_string(MaxHeaderLines);
    return std::string();
  }
  std::string out = std::string("MocapSensorTable") + d + "1\n";
  out += std::string("FrameRate") + d + Number(t.FrameRate, -1) + "\n";
  if (t.HasPosition)
  {
    out += std::string("Units") + d + field(t.Units) + "\n";
  }
  out += std::string("UpAxis") + d + t.UpAxis + "\n";
  if (t.HasOrientation)
  {
    out += std::string("Orientation") + d + "quaternion\n";
  }
  for (const auto& m : t.Metadata)
  {
    if (m.first.empty() || m.first.find_first_of(std::string("\"\r\n\t") + d) != std::string::npos)
    {
      error = "the header key " + Quote(m.first) + " cannot be written";
      return std::string();
    }
    out += m.first + d + field(m.second) + "\n";
  }
  out += t.FrameNumbers.empty() ? "" : std::string("frame") + d;
  out += "time";
  for (const auto& name : t.SensorNames)
  {
    if (t.HasPosition)
    {
      for (const char* c : { ".x", ".y", ".z" })
      {
        out += d + field(name + c);
      }
    }
    if (t.HasOrientation)
    {
      for (const char* c : { ".qw", ".qx", ".qy", ".qz" })
      {
        out += d + field(name + c);
      }
    }
  }
  out += "\n";
  for (std::size_t f = 0; f < F; ++f)
  {
    if (!t.FrameNumbers.empty())
    {
      out += Number(t.FrameNumbers[f], -1) + d;
    }
    out += Number(t.Times[f], options.TimeDigits);
    for (std::size_t s = 0; s < S; ++s)
    {
      const std::size_t i = f * S + s;
      const bool valid = t.Valid[i] != 0;
      if (t.HasPosition)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double v = t.Positions[3 * i + c];
          out += d;
          out += valid && std::isfinite(v) ? Number(v, options.PositionDigits) : "";
        }
      }
      if (t.HasOrientation)
      {
        for (int c = 0; c < 4; ++c)
        {
          const double v = t.Orientations[4 * i + c];
          out += d;
          out += valid && std::isfinite(v) ? Number(v, options.QuaternionDigits) : "";
        }
      }
    }
    out += "\n";
  }
  return out;
}
} // namespace sensors
} // namespace mocap
