#include "MocapC3DFile.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace mocap
{
namespace c3d
{
namespace
{
std::string Hex(unsigned value)
{
  std::ostringstream s;
  s << "0x" << std::hex << value;
  return s.str();
}

std::string Trim(const std::string& text)
{
  std::size_t end = text.size();
  while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\0' || text[end - 1] == '\t'))
  {
    --end;
  }
  std::size_t begin = 0;
  while (begin < end && (text[begin] == ' ' || text[begin] == '\0'))
  {
    ++begin;
  }
  return text.substr(begin, end - begin);
}

std::string Upper(std::string text)
{
  for (char& c : text)
  {
    if (c >= 'a' && c <= 'z')
    {
      c = static_cast<char>(c - 'a' + 'A');
    }
  }
  return text;
}

float FloatFromBits(std::uint32_t bits)
{
  float value;
  std::memcpy(&value, &bits, 4);
  return value;
}

// Reads multi-byte values in the file's processor format.
struct Codec
{
  Processor Proc = Processor::Intel;

  std::uint16_t U16(const std::uint8_t* p) const
  {
    return this->Proc == Processor::MIPS ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
                                         : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  }
  std::int16_t I16(const std::uint8_t* p) const { return static_cast<std::int16_t>(this->U16(p)); }
  double F32(const std::uint8_t* p) const
  {
    switch (this->Proc)
    {
      case Processor::DEC:
        return DecFloat(p);
      case Processor::MIPS:
        return FloatFromBits((std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
                             (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]));
      default:
        return FloatFromBits(std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                             (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24));
    }
  }
};

void PutU16(std::uint8_t* p, std::uint16_t v)
{
  p[0] = static_cast<std::uint8_t>(v & 0xff);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

void PutF32(std::uint8_t* p, float v)
{
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  p[0] = static_cast<std::uint8_t>(bits & 0xff);
  p[1] = static_cast<std::uint8_t>((bits >> 8) & 0xff);
  p[2] = static_cast<std::uint8_t>((bits >> 16) & 0xff);
  p[3] = static_cast<std::uint8_t>(bits >> 24);
}

bool IsParameterType(int type)
{
  return type == Char || type == Byte || type == Int16 || type == Float;
}

std::size_t ElementSize(int type)
{
  return static_cast<std::size_t>(type < 0 ? -type : type);
}

std::string Where(std::size_t offset)
{
  return " (byte " + std::to_string(offset) + ")";
}
} // namespace

double DecFloat(const std::uint8_t* bytes)
{
  const unsigned word0 = bytes[0] | (bytes[1] << 8);
  const unsigned word1 = bytes[2] | (bytes[3] << 8);
  const unsigned sign = word0 >> 15;
  const int exponent = static_cast<int>((word0 >> 7) & 0xff);
  const std::uint32_t fraction = ((word0 & 0x7fu) << 16) | word1;
  if (exponent == 0)
  {
    // Zero, or the "reserved operand" (sign set), which faults on a VAX: not a number.
    return sign ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  }
  // VAX F: 0.1fff... x 2^(e-128), hidden bit included: (2^23 + f) / 2^24 * 2^(e-128).
  const double magnitude = std::ldexp(static_cast<double>(fraction | 0x800000u), exponent - 152);
  return sign ? -magnitude : magnitude;
}

// ---------------------------------------------------------------------------------------------
// Record

std::size_t Record::Count() const
{
  std::size_t n = 1;
  for (int d : this->Dimensions)
  {
    n *= static_cast<std::size_t>(d);
  }
  return n;
}

double Record::Number(std::size_t i) const
{
  if (this->IsGroup || i >= this->Count())
  {
    return 0.0;
  }
  const std::size_t size = ElementSize(this->Type);
  if ((i + 1) * size > this->Data.size())
  {
    return 0.0;
  }
  const std::uint8_t* p = this->Data.data() + i * size;
  switch (this->Type)
  {
    case Byte:
      return p[0];
    case Int16:
    {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case Float:
    {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default:
      return 0.0;
  }
}

std::vector<std::string> Record::RawStrings() const
{
  std::vector<std::string> result;
  if (this->Type != Char || this->IsGroup)
  {
    return result;
  }
  if (this->Dimensions.empty())
  {
    if (!this->Data.empty())
    {
      result.emplace_back(1, static_cast<char>(this->Data[0]));
    }
    return result;
  }
  const std::size_t width = static_cast<std::size_t>(this->Dimensions[0]);
  const std::size_t count = width > 0 ? this->Count() / width : 0;
  for (std::size_t i = 0; i < count && (i + 1) * width <= this->Data.size(); ++i)
  {
    result.emplace_back(reinterpret_cast<const char*>(this->Data.data()) + i * width, width);
  }
  return result;
}

std::vector<std::string> Record::Strings() const
{
  std::vector<std::string> result = this->RawStrings();
  for (auto& s : result)
  {
    s = Trim(s);
  }
  return result;
}

void Record::SetInt16(const std::vector<int>& values)
{
  this->Type = Int16;
  this->Dimensions.clear();
  if (values.size() != 1)
  {
    this->Dimensions.push_back(static_cast<int>(values.size()));
  }
  this->Data.resize(values.size() * 2);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    const std::int16_t v = static_cast<std::int16_t>(values[i]);
    std::memcpy(this->Data.data() + 2 * i, &v, 2);
  }
}

void Record::SetFloat(const std::vector<float>& values)
{
  this->Type = Float;
  this->Dimensions.clear();
  if (values.size() != 1)
  {
    this->Dimensions.push_back(static_cast<int>(values.size()));
  }
  this->Data.resize(values.size() * 4);
  if (!values.empty())
  {
    std::memcpy(this->Data.data(), values.data(), values.size() * 4);
  }
}

void Record::SetStrings(const std::vector<std::string>& values, int width)
{
  this->Type = Char;
  this->Dimensions = { width, static_cast<int>(values.size()) };
  this->Data.assign(static_cast<std::size_t>(width) * values.size(), ' ');
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    const std::size_t n = std::min(values[i].size(), static_cast<std::size_t>(width));
    std::memcpy(this->Data.data() + i * width, values[i].data(), n);
  }
}

void Record::SetString(const std::string& value)
{
  this->Type = Char;
  this->Dimensions = { static_cast<int>(value.size()) };
  this->Data.assign(value.begin(), value.end());
}

// ---------------------------------------------------------------------------------------------
// File

const Record* File::FindGroup(const std::string& group) const
{
  for (const auto& r : this->Records)
  {
    if (r.IsGroup && Upper(r.Name) == group)
    {
      return &r;
    }
  }
  return nullptr;
}

const Record* File::Find(const std::string& group, const std::string& name) const
{
  const Record* g = this->FindGroup(group);
  if (!g)
  {
    return nullptr;
  }
  for (const auto& r : this->Records)
  {
    if (!r.IsGroup && r.GroupId == g->GroupId && Upper(r.Name) == name)
    {
      return &r;
    }
  }
  return nullptr;
}

Record* File::Find(const std::string& group, const std::string& name)
{
  return const_cast<Record*>(static_cast<const File*>(this)->Find(group, name));
}

std::string File::GroupName(int id) const
{
  for (const auto& r : this->Records)
  {
    if (r.IsGroup && r.GroupId == id)
    {
      return r.Name;
    }
  }
  return std::string();
}

int File::EnsureGroup(const std::string& group)
{
  if (const Record* g = this->FindGroup(group))
  {
    return g->GroupId;
  }
  int id = 0;
  for (const auto& r : this->Records)
  {
    id = std::max(id, r.GroupId);
  }
  Record g;
  g.IsGroup = true;
  g.GroupId = id + 1;
  g.Name = group;
  this->Records.push_back(g);
  return g.GroupId;
}

Record& File::Ensure(const std::string& group, const std::string& name)
{
  if (Record* r = this->Find(group, name))
  {
    return *r;
  }
  const int id = this->EnsureGroup(group);
  Record r;
  r.GroupId = id;
  r.Name = name;
  // After the group's last parameter (or the group itself), to keep groups together.
  std::size_t at = this->Records.size();
  for (std::size_t i = 0; i < this->Records.size(); ++i)
  {
    if (this->Records[i].GroupId == id)
    {
      at = i + 1;
    }
  }
  this->Records.insert(this->Records.begin() + static_cast<std::ptrdiff_t>(at), r);
  return this->Records[at];
}

void File::Remove(const std::string& group, const std::string& name)
{
  const Record* r = this->Find(group, name);
  if (r)
  {
    this->Records.erase(this->Records.begin() + (r - this->Records.data()));
  }
}

std::vector<std::string> File::ConcatenatedStrings(const std::string& group,
                                                   const std::string& name) const
{
  std::vector<std::string> result;
  if (const Record* r = this->Find(group, name))
  {
    result = r->Strings();
  }
  for (int k = 2; k < 100; ++k)
  {
    const Record* more = this->Find(group, name + std::to_string(k));
    if (!more)
    {
      break;
    }
    const auto s = more->Strings();
    result.insert(result.end(), s.begin(), s.end());
  }
  return result;
}

double File::Number(const std::string& group, const std::string& name, double fallback) const
{
  const Record* r = this->Find(group, name);
  if (!r || r->Type == Char || r->Count() == 0)
  {
    return fallback;
  }
  return r->Number(0);
}

// ---------------------------------------------------------------------------------------------
// Parsing

bool ParseHeaderAndParameters(const std::uint8_t* data, std::size_t size, File& file,
                              std::string& error, std::vector<std::string>& warnings)
{
  file = File();
  if (size == 0)
  {
    error = "the file is empty";
    return false;
  }
  if (size < BlockSize)
  {
    error =
      "the file is " + std::to_string(size) + " bytes long, shorter than the 512-byte C3D header";
    return false;
  }
  Header& h = file.Head;
  h.ParameterBlock = data[0];
  h.Key = data[1];
  if (h.Key != 0x50)
  {
    error = "not a C3D file: byte 1 is " + Hex(h.Key) + ", a C3D header has 0x50 there";
    return false;
  }
  if (h.ParameterBlock == 0)
  {
    error = "the header's parameter-block pointer (byte 0) is 0";
    return false;
  }
  const std::size_t paramOffset = (static_cast<std::size_t>(h.ParameterBlock) - 1) * BlockSize;
  if (paramOffset + 4 > size)
  {
    error = "the header points to a parameter section at block " +
      std::to_string(h.ParameterBlock) + Where(paramOffset) + ", past the end of the file";
    return false;
  }
  const std::uint8_t procByte = data[paramOffset + 3];
  if (procByte < 84 || procByte > 86)
  {
    error = "unknown processor type " + std::to_string(procByte) + " in the parameter section" +
      Where(paramOffset + 3) + " (84 Intel, 85 DEC, 86 MIPS)";
    return false;
  }
  file.Proc = static_cast<Processor>(procByte);
  Codec codec{ file.Proc };

  // Header words (1-based word w at byte 2*(w-1)).
  h.PointCount = codec.U16(data + 2);
  h.AnalogPerFrame = codec.U16(data + 4);
  h.FirstFrame = codec.U16(data + 6);
  h.LastFrame = codec.U16(data + 8);
  h.MaxInterpolationGap = codec.U16(data + 10);
  h.Scale = static_cast<float>(codec.F32(data + 12));
  h.DataStart = codec.U16(data + 16);
  h.AnalogSamplesPerFrame = codec.U16(data + 18);
  h.FrameRate = static_cast<float>(codec.F32(data + 20));
  h.LabelRangeKey = codec.U16(data + 294);
  h.LabelRangeBlock = codec.U16(data + 296);
  h.EventKey = codec.U16(data + 298);
  h.EventCount = codec.U16(data + 300);
  if (h.EventCount > MaxHeaderEvents)
  {
    warnings.push_back("the header declares " + std::to_string(h.EventCount) + " events" +
                       Where(300) + "; it has room for 18: reading 18");
    h.EventCount = MaxHeaderEvents;
  }
  for (int i = 0; i < MaxHeaderEvents; ++i)
  {
    h.EventTimes[i] = static_cast<float>(codec.F32(data + 304 + 4 * i));
    h.EventDisplay[i] = data[376 + i];
    h.EventLabels[i].assign(reinterpret_cast<const char*>(data) + 396 + 4 * i, 4);
  }

  // The parameter section: records until a zero name length / id, or a zero offset.
  const std::size_t declaredEnd = paramOffset + BlockSize * data[paramOffset + 2];
  const std::size_t end = size;
  std::size_t p = paramOffset + 4;
  std::size_t lastEnd = p;
  while (true)
  {
    if (p + 2 > end)
    {
      warnings.push_back("the parameter section ends without a terminating record" + Where(p));
      break;
    }
    const int nameLength = static_cast<std::int8_t>(data[p]);
    const int id = static_cast<std::int8_t>(data[p + 1]);
    if (nameLength == 0 || id == 0)
    {
      break;
    }
    Record r;
    const std::size_t n = static_cast<std::size_t>(nameLength < 0 ? -nameLength : nameLength);
    r.Locked = nameLength < 0;
    r.IsGroup = id < 0;
    r.GroupId = id < 0 ? -id : id;
    if (p + 2 + n + 2 > end)
    {
      error = "the parameter section is truncated in a record name" + Where(p);
      return false;
    }
    r.Name.assign(reinterpret_cast<const char*>(data) + p + 2, n);
    const std::size_t offsetAt = p + 2 + n;
    const std::uint16_t offset = codec.U16(data + offsetAt);
    std::size_t q = offsetAt + 2;
    const std::size_t limit = offset != 0 ? std::min(end, offsetAt + offset) : end;
    bool keep = true;
    if (!r.IsGroup)
    {
      if (q + 2 > end)
      {
        error = "the parameter section is truncated in parameter " + r.Name + Where(q);
        return false;
      }
      r.Type = static_cast<std::int8_t>(data[q]);
      const std::size_t dims = data[q + 1];
      q += 2;
      if (q + dims > end)
      {
        error = "the parameter section is truncated in the dimensions of " + r.Name + Where(q);
        return false;
      }
      std::size_t count = 1;
      for (std::size_t d = 0; d < dims; ++d)
      {
        r.Dimensions.push_back(data[q + d]);
        count *= data[q + d];
        if (count > end)
        {
          count = end + 1; // saturate: checked against the bytes left just below
        }
      }
      q += dims;
      if (!IsParameterType(r.Type))
      {
        warnings.push_back("parameter " + r.Name + " has unknown type " + std::to_string(r.Type) +
                           Where(p) + ": skipped");
        keep = false;
      }
      else
      {
        const std::size_t bytes = count * ElementSize(r.Type);
        if (count > end || q + bytes > end)
        {
          error = "parameter " + r.Name + Where(p) + " declares " + std::to_string(count) +
            " elements, more than the file holds";
          return false;
        }
        r.Data.resize(bytes);
        for (std::size_t i = 0; i < count; ++i)
        {
          const std::uint8_t* src = data + q + i * ElementSize(r.Type);
          if (r.Type == Int16)
          {
            const std::int16_t v = codec.I16(src);
            std::memcpy(r.Data.data() + 2 * i, &v, 2);
          }
          else if (r.Type == Float)
          {
            const float v = static_cast<float>(codec.F32(src));
            std::memcpy(r.Data.data() + 4 * i, &v, 4);
          }
          else
          {
            r.Data[i] = src[0];
          }
        }
        q += bytes;
      }
    }
    if (q < end && q < limit)
    {
      const std::size_t length = data[q];
      const std::size_t available = std::min(end, limit) - (q + 1);
      r.Description.assign(reinterpret_cast<const char*>(data) + q + 1,
                           std::min(length, available));
      q += 1 + std::min(length, available);
    }
    if (keep)
    {
      file.Records.push_back(std::move(r));
    }
    lastEnd = std::max(lastEnd, q);
    if (offset == 0)
    {
      break;
    }
    const std::size_t next = offsetAt + offset;
    if (next >= end)
    {
      warnings.push_back("a parameter record points past the end of the parameter section" +
                         Where(offsetAt));
      break;
    }
    p = next;
  }
  file.ParameterEnd = lastEnd;
  if (lastEnd > declaredEnd)
  {
    warnings.push_back("the parameter section runs to byte " + std::to_string(lastEnd) +
                       ", past the " + std::to_string(data[paramOffset + 2]) +
                       " blocks it declares");
  }
  // Parameters whose group does not exist cannot be named; keep them under a made-up group.
  for (const auto& r : file.Records)
  {
    if (!r.IsGroup && file.GroupName(r.GroupId).empty())
    {
      warnings.push_back("parameter " + r.Name + " belongs to group " + std::to_string(r.GroupId) +
                         ", which the file does not define");
    }
  }
  return true;
}

namespace
{
bool Finite(double v)
{
  return std::isfinite(v);
}

// Value i of an INT16 record read as an unsigned 16-bit word (counts and frame numbers of 32768
// or more are stored so): through int16_t, since converting the negative double that such a
// word reads as straight to an unsigned type is undefined (found by fuzzing).
std::uint16_t UnsignedWord(const Record& r, std::size_t i)
{
  return static_cast<std::uint16_t>(static_cast<std::int16_t>(r.Number(i)));
}

std::uint64_t TrialField(const File& file, const char* name, bool& present)
{
  present = false;
  const Record* r = file.Find("TRIAL", name);
  if (!r || r->Type != Int16 || r->Count() < 2)
  {
    return 0;
  }
  present = true;
  // Two unsigned 16-bit words, low first.
  return UnsignedWord(*r, 0) + 65536 * std::uint64_t(UnsignedWord(*r, 1));
}

std::uint64_t UnsignedCount(const Record* r)
{
  if (!r || r->Count() == 0)
  {
    return 0;
  }
  if (r->Type == Int16)
  {
    return UnsignedWord(*r, 0);
  }
  const double v = r->Number(0);
  return v > 0 && v < 4.0e18 ? static_cast<std::uint64_t>(v) : 0;
}
} // namespace

bool ComputeLayout(const File& file, std::uint64_t fileSize, Layout& layout, std::string& error,
                   std::vector<std::string>& warnings)
{
  layout = Layout();
  const Header& h = file.Head;

  const Record* used = file.Find("POINT", "USED");
  layout.Points = used ? static_cast<std::size_t>(UnsignedCount(used)) : h.PointCount;
  if (used && layout.Points != h.PointCount)
  {
    warnings.push_back("the header says " + std::to_string(h.PointCount) +
                       " points, POINT:USED says " + std::to_string(layout.Points) +
                       ": using POINT:USED");
  }

  layout.Scale = file.Number("POINT", "SCALE", h.Scale);
  if (!Finite(layout.Scale))
  {
    error = "POINT:SCALE is not a finite number";
    return false;
  }
  // A scale of 0 says nothing of the data format (its sign does), and integer coordinates
  // times 0 would all be 0: the header's scale, or the data section's size, decides below.
  bool scaleZero = layout.Scale == 0.0;
  if (scaleZero && Finite(h.Scale) && h.Scale != 0.0f)
  {
    warnings.push_back("POINT:SCALE is 0: using the header's scale " + std::to_string(h.Scale));
    layout.Scale = h.Scale;
    scaleZero = false;
  }
  layout.IsFloat = layout.Scale < 0;

  double rate = file.Number("POINT", "RATE", h.FrameRate);
  if (!Finite(rate) || rate <= 0)
  {
    if (Finite(h.FrameRate) && h.FrameRate > 0)
    {
      warnings.push_back("POINT:RATE is not a positive number: using the header's rate");
      rate = h.FrameRate;
    }
    else
    {
      error = "the file has no valid frame rate (POINT:RATE and header word 11 are " +
        std::to_string(rate) + ")";
      return false;
    }
  }
  layout.PointRate = rate;

  // Data start: POINT:DATA_START preferred over the header when it points inside the file.
  // Neither may point into the header or the parameter section.
  const std::uint64_t firstFree =
    std::max<std::uint64_t>(2, (file.ParameterEnd + BlockSize - 1) / BlockSize + 1);
  const Record* ds = file.Find("POINT", "DATA_START");
  std::uint64_t block = h.DataStart;
  if (ds && ds->Type == Int16 && ds->Count() > 0)
  {
    const std::uint64_t pblock = UnsignedCount(ds);
    if (pblock >= firstFree && (pblock - 1) * BlockSize <= fileSize)
    {
      if (pblock != h.DataStart)
      {
        warnings.push_back("the header's data start (block " + std::to_string(h.DataStart) +
                           ") differs from POINT:DATA_START (block " + std::to_string(pblock) +
                           "): using POINT:DATA_START");
      }
      block = pblock;
    }
    else if (pblock >= 2 && pblock < firstFree)
    {
      warnings.push_back("POINT:DATA_START (block " + std::to_string(pblock) +
        ") points into the parameter section: using the header's data start (block " +
        std::to_string(h.DataStart) + ")");
    }
  }
  if (block < 2)
  {
    error = "the data section starts at block " + std::to_string(block) +
      ", which is not after the header";
    return false;
  }
  if (block < firstFree)
  {
    error = "the data section starts at block " + std::to_string(block) + " (byte " +
      std::to_string((block - 1) * BlockSize) + "), inside the parameter section, which runs to " +
      "byte " + std::to_string(file.ParameterEnd) + " (header word 9 and POINT:DATA_START are " +
      std::to_string(h.DataStart) + " and " +
      (ds && ds->Count() > 0 ? std::to_string(UnsignedCount(ds)) : std::string("absent")) + ")";
    return false;
  }
  layout.DataOffset = (block - 1) * BlockSize;

  // Analog channels and samples per frame.
  const Record* aused = file.Find("ANALOG", "USED");
  const double analogRateParameter = file.Number("ANALOG", "RATE", 0.0);
  std::size_t channels = 0;
  std::size_t samples = 0;
  if (aused)
  {
    channels = static_cast<std::size_t>(UnsignedCount(aused));
  }
  else if (h.AnalogSamplesPerFrame > 0)
  {
    channels = h.AnalogPerFrame / h.AnalogSamplesPerFrame;
  }
  if (channels > 0)
  {
    const double ratio = Finite(analogRateParameter) ? analogRateParameter / rate : 0.0;
    if (h.AnalogSamplesPerFrame > 0 && h.AnalogPerFrame == channels * h.AnalogSamplesPerFrame)
    {
      samples = h.AnalogSamplesPerFrame;
    }
    else if (ratio >= 0.5 && ratio < 65536)
    {
      samples = static_cast<std::size_t>(std::lround(ratio));
      warnings.push_back("the header's analog counts (" + std::to_string(h.AnalogPerFrame) +
                         " values, " + std::to_string(h.AnalogSamplesPerFrame) +
                         " samples per frame) disagree"
                         " with ANALOG:USED " +
                         std::to_string(channels) +
                         ": using ANALOG:RATE / POINT:RATE = " + std::to_string(samples));
    }
    else if (h.AnalogPerFrame % channels == 0 && h.AnalogPerFrame > 0)
    {
      samples = h.AnalogPerFrame / channels;
    }
    else
    {
      warnings.push_back("cannot tell how many samples per frame the " + std::to_string(channels) +
                         " analog channels have: analog data ignored");
      channels = 0;
    }
  }
  layout.AnalogChannels = channels;
  layout.AnalogSamplesPerFrame = channels > 0 ? samples : 0;
  layout.AnalogRate = analogRateParameter > 0 && Finite(analogRateParameter)
    ? analogRateParameter
    : static_cast<double>(layout.AnalogSamplesPerFrame) * rate;
  if (channels > 0)
  {
    const Record* format = file.Find("ANALOG", "FORMAT");
    if (format && format->Type == Char)
    {
      const auto f = format->Strings();
      layout.AnalogUnsigned = !f.empty() && Upper(f[0]) == "UNSIGNED";
    }
    double gen = file.Number("ANALOG", "GEN_SCALE", 1.0);
    if (!Finite(gen))
    {
      warnings.push_back("ANALOG:GEN_SCALE is not finite: using 1");
      gen = 1.0;
    }
    const Record* scale = file.Find("ANALOG", "SCALE");
    const Record* offset = file.Find("ANALOG", "OFFSET");
    const std::size_t nscale = scale && scale->Type != Char ? scale->Count() : 0;
    const std::size_t noffset = offset && offset->Type != Char ? offset->Count() : 0;
    if (nscale < channels || noffset < channels)
    {
      warnings.push_back("ANALOG:SCALE has " + std::to_string(nscale) + " and ANALOG:OFFSET " +
                         std::to_string(noffset) + " values for " + std::to_string(channels) +
                         " channels: the others use scale 1, offset 0");
    }
    layout.AnalogScale.resize(channels);
    layout.AnalogOffset.resize(channels);
    for (std::size_t c = 0; c < channels; ++c)
    {
      const double s = c < nscale ? scale->Number(c) : 1.0;
      double o = c < noffset ? offset->Number(c) : 0.0;
      if (layout.AnalogUnsigned && offset && offset->Type == Int16 && c < noffset)
      {
        o = static_cast<std::uint16_t>(static_cast<std::int16_t>(o));
      }
      layout.AnalogScale[c] = s * gen;
      layout.AnalogOffset[c] = o;
    }
  }

  // Frame range: long counts first (POINT:FRAMES as float, LONG_FRAMES, TRIAL fields).
  const std::uint64_t headerFrames =
    h.LastFrame >= h.FirstFrame ? std::uint64_t(h.LastFrame) - h.FirstFrame + 1 : 0;
  const Record* frames = file.Find("POINT", "FRAMES");
  const Record* longFrames = file.Find("POINT", "LONG_FRAMES");
  bool hasStart = false;
  bool hasEnd = false;
  const std::uint64_t trialStart = TrialField(file, "ACTUAL_START_FIELD", hasStart);
  const std::uint64_t trialEnd = TrialField(file, "ACTUAL_END_FIELD", hasEnd);
  const bool trialValid = hasStart && hasEnd && trialStart >= 1 && trialEnd >= trialStart;
  std::uint64_t declared = headerFrames;
  if (frames && frames->Type == Float)
  {
    declared = UnsignedCount(frames);
  }
  else if (longFrames && longFrames->Type == Float && UnsignedCount(longFrames) > 0)
  {
    declared = UnsignedCount(longFrames);
  }
  else if (trialValid && trialEnd - trialStart + 1 > 65535)
  {
    declared = trialEnd - trialStart + 1;
  }
  else if (frames)
  {
    declared = UnsignedCount(frames);
    if (declared != headerFrames)
    {
      warnings.push_back("the header's frame range " + std::to_string(h.FirstFrame) + "-" +
                         std::to_string(h.LastFrame) + " disagrees with POINT:FRAMES " +
                         std::to_string(declared) + ": using POINT:FRAMES");
    }
  }
  layout.DeclaredFrames = declared;
  layout.FirstFrame = trialValid ? static_cast<std::uint32_t>(std::min<std::uint64_t>(
                                     trialStart, std::numeric_limits<std::uint32_t>::max()))
                                 : std::max<std::uint32_t>(1, h.FirstFrame);

  const std::size_t words = 4 * layout.Points + channels * layout.AnalogSamplesPerFrame;
  const std::uint64_t room = fileSize > layout.DataOffset ? fileSize - layout.DataOffset : 0;
  if (scaleZero && layout.Points > 0)
  {
    // Only a float file can hold coordinates with a scale of 0: it is one when the data
    // section holds the declared frames as floats.
    if (declared == 0 || declared * words * 4 > room)
    {
      error = "POINT:SCALE is 0 (and so is the header's): integer coordinates would all be 0, "
              "and the data section (" +
        std::to_string(room) + " bytes) does not hold the " + std::to_string(declared) +
        " declared frames as floats";
      return false;
    }
    warnings.push_back("POINT:SCALE is 0: the data section holds the " +
      std::to_string(declared) +
      " declared frames as floats, so the file is read as a float file (residuals unscaled)");
    layout.IsFloat = true;
    layout.Scale = -1.0;
  }
  layout.FrameBytes = words * (layout.IsFloat ? 4 : 2);
  if (layout.FrameBytes == 0)
  {
    layout.Frames = 0;
    return true;
  }
  const std::uint64_t available = room / layout.FrameBytes;
  if (declared > available)
  {
    warnings.push_back("the file declares " + std::to_string(declared) + " frames of " +
                       std::to_string(layout.FrameBytes) + " bytes from byte " +
                       std::to_string(layout.DataOffset) + ", but only " +
                       std::to_string(available) + " complete frames are there: reading those");
    declared = available;
  }
  layout.Frames = static_cast<std::size_t>(declared);
  return true;
}

namespace
{
// The events of group `group` (EVENT, as the C3D User Guide has it, or EVENTS, as BKIN
// Dexterit-E writes): TIMES as 2 x N (minutes, seconds) or as N seconds; USED, or as many
// as TIMES holds.
std::vector<Event> GroupEvents(const File& file, const std::string& group)
{
  std::vector<Event> events;
  const Record* times = file.Find(group, "TIMES");
  if (!times || times->Type != Float || times->Count() == 0)
  {
    return events;
  }
  const bool minutesAndSeconds = times->Dimensions.size() == 2 && times->Dimensions[0] == 2;
  const std::size_t available = minutesAndSeconds ? times->Count() / 2 : times->Count();
  const double usedValue = file.Number(group, "USED", static_cast<double>(available));
  std::size_t used = usedValue > 0 ? static_cast<std::size_t>(usedValue) : 0;
  used = std::min(used, available);
  const auto labels = file.ConcatenatedStrings(group, "LABELS");
  const auto contexts = file.ConcatenatedStrings(group, "CONTEXTS");
  const auto descriptions = file.ConcatenatedStrings(group, "DESCRIPTIONS");
  for (std::size_t i = 0; i < used; ++i)
  {
    Event e;
    e.Label = i < labels.size() ? labels[i] : std::string();
    e.Context = i < contexts.size() ? contexts[i] : std::string();
    e.Description = i < descriptions.size() ? descriptions[i] : std::string();
    e.Time = minutesAndSeconds ? times->Number(2 * i) * 60.0 + times->Number(2 * i + 1)
                               : times->Number(i);
    events.push_back(e);
  }
  return events;
}
} // namespace

std::vector<Event> Events(const File& file)
{
  for (const char* group : { "EVENT", "EVENTS" })
  {
    std::vector<Event> events = GroupEvents(file, group);
    if (!events.empty())
    {
      return events;
    }
  }
  std::vector<Event> events;
  for (int i = 0; i < file.Head.EventCount && i < MaxHeaderEvents; ++i)
  {
    Event e;
    e.Label = Trim(file.Head.EventLabels[i]);
    e.Time = file.Head.EventTimes[i];
    events.push_back(e);
  }
  return events;
}

namespace
{
std::vector<std::string> Labels(const File& file, const char* group, std::size_t count,
                                const char* prefix, std::vector<std::string>& warnings)
{
  std::vector<std::string> labels = file.ConcatenatedStrings(group, "LABELS");
  if (labels.size() < count)
  {
    warnings.push_back(std::string(group) + ":LABELS has " + std::to_string(labels.size()) +
                       " labels for " + std::to_string(count) + " used: the others are named " +
                       prefix + "<n>");
  }
  labels.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    if (labels[i].empty())
    {
      labels[i] = prefix + std::to_string(i + 1);
    }
  }
  return labels;
}

struct IntelFloat
{
  static double F(const std::uint8_t* p)
  {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  static std::int16_t I(const std::uint8_t* p)
  {
    std::int16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
};
struct GenericCodec
{
  Codec C;
  double F(const std::uint8_t* p) const { return this->C.F32(p); }
  std::int16_t I(const std::uint8_t* p) const { return this->C.I16(p); }
};

template <bool IsFloat, typename Reader>
std::size_t Decode(const Reader& rd, const Layout& layout, const std::uint8_t* bytes,
                   std::size_t frames, std::size_t firstFrame, const Destination& out)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double scale = layout.Scale;
  const double residualScale = std::fabs(scale);
  const std::size_t P = layout.Points;
  const std::size_t C = layout.AnalogChannels;
  const std::size_t S = layout.AnalogSamplesPerFrame;
  const std::size_t word = IsFloat ? 4 : 2;
  const bool analog = C > 0 && out.Analog.size() >= C;
  std::size_t nonFinite = 0;
  for (std::size_t f = 0; f < frames; ++f)
  {
    const std::uint8_t* p = bytes + f * layout.FrameBytes;
    const std::size_t base = (firstFrame + f) * P;
    for (std::size_t j = 0; j < P; ++j, p += 4 * word)
    {
      double x, y, z;
      bool valid;
      int residualByte;
      if (IsFloat)
      {
        x = rd.F(p);
        y = rd.F(p + 4);
        z = rd.F(p + 8);
        const double w = rd.F(p + 12);
        valid = w >= 0.0; // false for NaN too
        residualByte = valid ? (w < 65536.0 ? static_cast<int>(w) & 0xff : 0) : 0;
      }
      else
      {
        x = rd.I(p) * scale;
        y = rd.I(p + 2) * scale;
        z = rd.I(p + 4) * scale;
        const std::int16_t w = rd.I(p + 6);
        valid = w >= 0;
        residualByte = w & 0xff;
      }
      if (valid && !(Finite(x) && Finite(y) && Finite(z)))
      {
        valid = false;
        ++nonFinite;
      }
      const std::size_t k = base + j;
      if (out.Points)
      {
        double* xyz = out.Points + 3 * k;
        xyz[0] = valid ? x : nan;
        xyz[1] = valid ? y : nan;
        xyz[2] = valid ? z : nan;
      }
      if (out.Residuals)
      {
        out.Residuals[k] = valid ? residualByte * residualScale : -1.0;
      }
      if (out.Valid)
      {
        out.Valid[k] = valid ? 1 : 0;
      }
    }
    if (!analog)
    {
      continue;
    }
    const std::size_t sampleBase = (firstFrame + f) * S;
    for (std::size_t s = 0; s < S; ++s)
    {
      for (std::size_t c = 0; c < C; ++c, p += word)
      {
        double raw;
        if (IsFloat)
        {
          raw = rd.F(p);
        }
        else
        {
          const std::int16_t v = rd.I(p);
          raw = layout.AnalogUnsigned ? static_cast<double>(static_cast<std::uint16_t>(v)) : v;
        }
        if (out.Analog[c])
        {
          out.Analog[c][sampleBase + s] = (raw - layout.AnalogOffset[c]) * layout.AnalogScale[c];
        }
      }
    }
  }
  return nonFinite;
}
} // namespace

std::vector<std::string> PointLabels(const File& file, std::size_t count,
                                     std::vector<std::string>& warnings)
{
  return Labels(file, "POINT", count, "M", warnings);
}

std::vector<std::string> AnalogLabels(const File& file, std::size_t count,
                                      std::vector<std::string>& warnings)
{
  return Labels(file, "ANALOG", count, "A", warnings);
}

std::size_t DecodeFrames(const File& file, const Layout& layout, const std::uint8_t* bytes,
                         std::size_t frames, std::size_t firstFrame, const Destination& out)
{
  if (file.Proc == Processor::Intel)
  {
    IntelFloat rd;
    return layout.IsFloat ? Decode<true>(rd, layout, bytes, frames, firstFrame, out)
                          : Decode<false>(rd, layout, bytes, frames, firstFrame, out);
  }
  GenericCodec rd{ Codec{ file.Proc } };
  return layout.IsFloat ? Decode<true>(rd, layout, bytes, frames, firstFrame, out)
                        : Decode<false>(rd, layout, bytes, frames, firstFrame, out);
}

bool DecodeBuffer(const std::uint8_t* data, std::size_t size, Decoded& result, std::string& error)
{
  result = Decoded();
  if (!ParseHeaderAndParameters(data, std::min(size, MaxPrefixBytes), result.Model, error,
                                result.Warnings))
  {
    return false;
  }
  if (!ComputeLayout(result.Model, size, result.Shape, error, result.Warnings))
  {
    return false;
  }
  const Layout& L = result.Shape;
  const std::size_t samples = L.Frames * L.Points;
  result.Points.resize(3 * samples);
  result.Residuals.resize(samples);
  result.Valid.resize(samples);
  result.Analog.assign(L.AnalogChannels, std::vector<double>(L.AnalogSamples()));
  Destination out;
  out.Points = result.Points.data();
  out.Residuals = result.Residuals.data();
  out.Valid = result.Valid.data();
  for (auto& a : result.Analog)
  {
    out.Analog.push_back(a.data());
  }
  if (L.Frames > 0)
  {
    DecodeFrames(result.Model, L, data + L.DataOffset, L.Frames, 0, out);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Writing (Intel, float)

bool SerializeHeaderAndParameters(File& file, std::vector<std::uint8_t>& bytes, std::string& error)
{
  // Parameter section size first: DATA_START depends on it, not the other way round.
  {
    Record& ds = file.Ensure("POINT", "DATA_START");
    if (ds.Type != Int16 || ds.Count() != 1 || ds.Data.size() != 2)
    {
      ds.SetInt16({ 0 });
    }
  }
  std::size_t section = 4;
  for (const auto& r : file.Records)
  {
    if (r.Name.empty() || r.Name.size() > 127)
    {
      error = "parameter name \"" + r.Name + "\" must have 1 to 127 characters";
      return false;
    }
    if (r.GroupId < 1 || r.GroupId > 127)
    {
      error = "group id " + std::to_string(r.GroupId) + " of " + r.Name + " is not in 1..127";
      return false;
    }
    section += 2 + r.Name.size() + 2 + 1 + std::min<std::size_t>(r.Description.size(), 255);
    if (!r.IsGroup)
    {
      if (r.Dimensions.size() > 255)
      {
        error = "parameter " + r.Name + " has too many dimensions";
        return false;
      }
      for (int d : r.Dimensions)
      {
        if (d < 0 || d > 255)
        {
          error = "parameter " + r.Name + " has a dimension of " + std::to_string(d) +
            " (C3D allows 0..255)";
          return false;
        }
      }
      if (r.Data.size() != r.Count() * ElementSize(r.Type))
      {
        error = "parameter " + r.Name + " holds " + std::to_string(r.Data.size()) +
          " bytes, its dimensions need " + std::to_string(r.Count() * ElementSize(r.Type));
        return false;
      }
      section += 2 + r.Dimensions.size() + r.Data.size();
    }
  }
  section += 2; // a terminating empty record
  const std::size_t blocks = (section + BlockSize - 1) / BlockSize;
  if (blocks > 255)
  {
    error = "the parameter section needs " + std::to_string(blocks) +
      " blocks, more than the 255 a C3D file can declare";
    return false;
  }
  const int dataStart = static_cast<int>(2 + blocks);
  file.Head.ParameterBlock = 2;
  file.Head.DataStart = static_cast<std::uint16_t>(dataStart);
  {
    const std::int16_t v = static_cast<std::int16_t>(dataStart);
    std::memcpy(file.Find("POINT", "DATA_START")->Data.data(), &v, 2);
  }

  bytes.assign(BlockSize * (1 + blocks), 0);
  std::uint8_t* h = bytes.data();
  const Header& hd = file.Head;
  h[0] = 2;
  h[1] = 0x50;
  PutU16(h + 2, hd.PointCount);
  PutU16(h + 4, hd.AnalogPerFrame);
  PutU16(h + 6, hd.FirstFrame);
  PutU16(h + 8, hd.LastFrame);
  PutU16(h + 10, hd.MaxInterpolationGap);
  PutF32(h + 12, hd.Scale);
  PutU16(h + 16, hd.DataStart);
  PutU16(h + 18, hd.AnalogSamplesPerFrame);
  PutF32(h + 20, hd.FrameRate);
  PutU16(h + 294, 0); // no label/range section is written
  PutU16(h + 296, 0);
  PutU16(h + 298, 12345);
  PutU16(h + 300, std::min<std::uint16_t>(hd.EventCount, MaxHeaderEvents));
  for (int i = 0; i < MaxHeaderEvents; ++i)
  {
    PutF32(h + 304 + 4 * i, hd.EventTimes[i]);
    h[376 + i] = hd.EventDisplay[i];
    std::string label = hd.EventLabels[i];
    label.resize(4, ' ');
    std::memcpy(h + 396 + 4 * i, label.data(), 4);
  }

  std::uint8_t* s = bytes.data() + BlockSize;
  s[0] = 1;
  s[1] = 0x50;
  s[2] = static_cast<std::uint8_t>(blocks);
  s[3] = static_cast<std::uint8_t>(Processor::Intel);
  std::size_t p = 4;
  for (std::size_t k = 0; k < file.Records.size(); ++k)
  {
    const Record& r = file.Records[k];
    const int n = static_cast<int>(r.Name.size());
    s[p] = static_cast<std::uint8_t>(static_cast<std::int8_t>(r.Locked ? -n : n));
    s[p + 1] =
      static_cast<std::uint8_t>(static_cast<std::int8_t>(r.IsGroup ? -r.GroupId : r.GroupId));
    std::memcpy(s + p + 2, r.Name.data(), r.Name.size());
    const std::size_t offsetAt = p + 2 + r.Name.size();
    std::size_t q = offsetAt + 2;
    if (!r.IsGroup)
    {
      s[q] = static_cast<std::uint8_t>(static_cast<std::int8_t>(r.Type));
      s[q + 1] = static_cast<std::uint8_t>(r.Dimensions.size());
      q += 2;
      for (int d : r.Dimensions)
      {
        s[q++] = static_cast<std::uint8_t>(d);
      }
      // Host data is little-endian IEEE already (checked by the build: x86/ARM little-endian).
      if (!r.Data.empty())
      {
        std::memcpy(s + q, r.Data.data(), r.Data.size());
      }
      q += r.Data.size();
    }
    const std::size_t length = std::min<std::size_t>(r.Description.size(), 255);
    s[q] = static_cast<std::uint8_t>(length);
    std::memcpy(s + q + 1, r.Description.data(), length);
    q += 1 + length;
    const bool last = k + 1 == file.Records.size();
    PutU16(s + offsetAt, last ? 0 : static_cast<std::uint16_t>(q - offsetAt));
    p = q;
  }
  return true;
}

void EncodeFloatFrame(const double* xyz, const float* residualWords, std::size_t points,
                      const float* analog, std::size_t analogValues, std::uint8_t* out)
{
  for (std::size_t j = 0; j < points; ++j, out += 16)
  {
    const float w = residualWords[j];
    if (w < 0)
    {
      PutF32(out, 0.0f);
      PutF32(out + 4, 0.0f);
      PutF32(out + 8, 0.0f);
      PutF32(out + 12, -1.0f);
    }
    else
    {
      PutF32(out, static_cast<float>(xyz[3 * j]));
      PutF32(out + 4, static_cast<float>(xyz[3 * j + 1]));
      PutF32(out + 8, static_cast<float>(xyz[3 * j + 2]));
      PutF32(out + 12, w);
    }
  }
  for (std::size_t i = 0; i < analogValues; ++i, out += 4)
  {
    PutF32(out, analog[i]);
  }
}
bool EncodeFloatData(const Layout& layout, double scale, const EncodeSource& source,
  std::uint64_t headBytes,
  const std::function<bool(const std::uint8_t* bytes, std::size_t size, std::string& error)>& sink,
  const std::function<void(double fraction)>& progress, std::string& error)
{
  const std::size_t P = layout.Points;
  const std::size_t C = layout.AnalogChannels;
  const std::size_t S = layout.AnalogSamplesPerFrame;
  const std::size_t F = source.Frames;
  const std::size_t frameBytes = layout.FrameBytes;
  if (source.Analog.size() != C || layout.AnalogScale.size() < C ||
    layout.AnalogOffset.size() < C || frameBytes != 4 * (4 * P + S * C))
  {
    error = "internal error: the layout does not describe the data to encode";
    return false;
  }
  const std::size_t chunk =
    frameBytes > 0 ? std::max<std::size_t>(1, (std::size_t(4) << 20) / frameBytes) : 1;
  std::vector<std::uint8_t> buffer(std::min(chunk, std::max<std::size_t>(F, 1)) * frameBytes);
  std::vector<float> words(P);
  std::vector<float> raw(C * S);
  std::uint64_t written = headBytes;
  for (std::size_t f0 = 0; f0 < F && frameBytes > 0; f0 += chunk)
  {
    const std::size_t n = std::min(chunk, F - f0);
    for (std::size_t f = f0; f < f0 + n; ++f)
    {
      for (std::size_t j = 0; j < P; ++j)
      {
        const std::size_t k = f * P + j;
        const double* p = source.Points + 3 * k;
        if (!source.Valid[k] || !std::isfinite(p[0]) || !std::isfinite(p[1]) ||
          !std::isfinite(p[2]))
        {
          words[j] = -1.0f;
          continue;
        }
        const double r = source.Residuals ? source.Residuals[k] : 0.0;
        words[j] =
          static_cast<float>(r > 0 && std::isfinite(r) ? std::min(255.0, std::round(r / scale)) : 0);
      }
      for (std::size_t s = 0; s < S; ++s)
      {
        for (std::size_t c = 0; c < C; ++c)
        {
          const double v = source.Analog[c][f * S + s];
          const double sc = layout.AnalogScale[c];
          raw[s * C + c] =
            static_cast<float>(sc != 0 ? v / sc + layout.AnalogOffset[c] : layout.AnalogOffset[c]);
        }
      }
      EncodeFloatFrame(source.Points + 3 * f * P, words.data(), P, raw.data(), raw.size(),
        buffer.data() + (f - f0) * frameBytes);
    }
    if (!sink(buffer.data(), n * frameBytes, error))
    {
      error += " (at byte " + std::to_string(written) + ")";
      return false;
    }
    written += n * frameBytes;
    if (progress)
    {
      progress(static_cast<double>(f0 + n) / static_cast<double>(F));
    }
  }
  const std::size_t pad = static_cast<std::size_t>((BlockSize - written % BlockSize) % BlockSize);
  const std::vector<std::uint8_t> zeros(pad, 0);
  return pad == 0 || sink(zeros.data(), pad, error);
}
} // namespace c3d
} // namespace mocap
