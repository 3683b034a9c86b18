#include "MocapHDF5File.h"

#include "MocapAtomicFile.h"

#include "MocapParallel.h"
#include "MocapTargetClones.h"

#include "vtkType.h"

#include <hdf5.h>

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

static_assert(sizeof(hid_t) == sizeof(mocap::hdf5::Id), "hid_t must be 64 bits (HDF5 >= 1.10)");

namespace mocap
{
namespace hdf5
{
namespace
{
// HDF5's atexit handler closes every file still open. A file whose H5Fclose failed (the disk
// filled, or the file-size limit was reached, while HDF5 flushed it) stays half-closed in
// HDF5's table, and closing it again at exit crashed the process (exit 139, issue 8) after
// the error had been reported. Every file here is closed by its Handle, and an uncommitted
// AtomicFile removes its temporary file, so there is nothing left for that handler to do: it
// is turned off before HDF5 initialises (when this library is loaded).
const bool NoHDF5AtExit = [] {
  H5dont_atexit();
  return true;
}();

// Deflate cannot expand data by more than about 1032:1; anything claiming more is a lie.
constexpr std::uint64_t MaximumExpansion = 1100;
// Room for the few bytes a tiny dataset may legitimately declare beyond its storage.
constexpr std::uint64_t ExpansionSlack = 65536;
// An attribute list longer than this is not something this code wrote.
constexpr hsize_t MaximumAttributeValues = 1u << 20;
// HDF5 chunks must stay below 4 GiB; keep ours far smaller so a read needs little scratch.
constexpr std::uint64_t MaximumChunkBytes = 16u << 20;
// No string attribute or dataset this code reads may need more scratch than this (the storage
// check bounds datasets far more tightly; this guards attributes).
constexpr std::size_t MaximumStringBytes = std::size_t(1) << 31;

std::string Quote(const std::string& s)
{
  return "'" + s + "'";
}

// Walks the error stack: the first entry is the API call, the last the innermost cause.
herr_t CollectError(unsigned n, const H5E_error2_t* err, void* data)
{
  auto* messages = static_cast<std::vector<std::string>*>(data);
  (void)n;
  if (err && err->desc && *err->desc)
  {
    messages->emplace_back(err->desc);
  }
  return 0;
}

herr_t CollectLink(hid_t, const char* name, const H5L_info_t*, void* data)
{
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

std::string WithCause(const std::string& what)
{
  const std::string cause = ErrorScope::Message();
  return cause.empty() ? what : what + " (HDF5: " + cause + ")";
}

Handle ScalarSpace()
{
  return Handle(H5Screate(H5S_SCALAR));
}

// Fixed-length, NUL-padded UTF-8 strings of `width` bytes. The format uses no variable-length
// types at all: their data live in HDF5's global heap, which HDF5 1.10 does not check well
// enough (a damaged heap reference crashes or hangs H5Dread), while fixed-size data is plain
// bytes whose size is checked before it is read.
Handle FixedStringType(std::size_t width)
{
  Handle type(H5Tcopy(H5T_C_S1));
  if (type.Valid())
  {
    H5Tset_size(type.Get(), std::max<std::size_t>(width, 1));
    H5Tset_strpad(type.Get(), H5T_STR_NULLPAD);
    H5Tset_cset(type.Get(), H5T_CSET_UTF8);
  }
  return type;
}

// {int64 length; char bytes[width]}: strings that hold NUL bytes, stored without loss.
Handle ByteStringType(std::size_t width)
{
  Handle bytes = FixedStringType(width);
  Handle type(H5Tcreate(H5T_COMPOUND, 8 + H5Tget_size(bytes.Get())));
  if (type.Valid())
  {
    H5Tinsert(type.Get(), "length", 0, H5T_NATIVE_INT64);
    H5Tinsert(type.Get(), "bytes", 8, bytes.Get());
  }
  return type;
}

std::size_t MaximumLength(const std::vector<std::string>& values)
{
  std::size_t width = 1;
  for (const auto& v : values)
  {
    width = std::max(width, v.size());
  }
  return width;
}

bool RemoveAttributeIfPresent(Id object, const char* name, std::string& error)
{
  const htri_t exists = H5Aexists(object, name);
  if (exists < 0 || (exists > 0 && H5Adelete(object, name) < 0))
  {
    error = WithCause(std::string("cannot replace attribute ") + Quote(name));
    return false;
  }
  return true;
}

// Number of values in an attribute's dataspace (scalar: 1), or -1 when it cannot be read.
hssize_t AttributeValues(hid_t attribute)
{
  Handle space(H5Aget_space(attribute));
  return space.Valid() ? H5Sget_simple_extent_npoints(space.Get()) : -1;
}

// A fixed-length HDF5 string as it was meant: cut at the first NUL, or trailing spaces trimmed.
std::string FixedString(const char* p, std::size_t size, H5T_str_t pad)
{
  std::size_t n = size;
  if (pad == H5T_STR_SPACEPAD)
  {
    while (n > 0 && p[n - 1] == ' ')
    {
      --n;
    }
  }
  else
  {
    n = static_cast<std::size_t>(std::find(p, p + size, '\0') - p);
  }
  return std::string(p, n);
}

// Reads `count` fixed-length strings of string type `fileType` from an attribute or dataset.
template <typename ReadFunction>
bool ReadStrings(hid_t fileType, std::size_t count, std::vector<std::string>& out,
                 std::string& error, ReadFunction read)
{
  out.clear();
  if (H5Tis_variable_str(fileType) != 0)
  {
    error = "holds variable-length strings, which this format does not use (format 1.0 stores "
            "fixed-length strings)";
    return false;
  }
  const std::size_t size = H5Tget_size(fileType);
  if (size == 0 || (count > 0 && size > MaximumStringBytes / count))
  {
    error = "declares " + std::to_string(count) + " strings of " + std::to_string(size) +
      " bytes, which is implausible";
    return false;
  }
  Handle memType(H5Tcopy(fileType));
  std::vector<char> buffer(count * size);
  if (count > 0 && read(memType.Get(), buffer.data()) < 0)
  {
    error = WithCause("cannot be read");
    return false;
  }
  const H5T_str_t pad = H5Tget_strpad(fileType);
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    out.push_back(FixedString(buffer.data() + i * size, size, pad));
  }
  return true;
}

// Large numeric datasets are filtered here, on all cores, and handed to HDF5 with
// H5Dwrite_chunk: HDF5 1.10 runs its filters on one thread, and deflate was 70% of writing a
// take. The bytes are exactly what HDF5's own pipeline (shuffle, deflate, Fletcher-32, in the
// order DatasetCreationList sets them) would store, so any HDF5 reader reads them.
constexpr std::uint64_t ParallelFilterBytes = 1u << 20;

// HDF5's H5_checksum_fletcher32 (H5checksum.c): 16-bit big-endian words, folded every 360.
// Within a block the word-by-word sums (sum1 += w; sum2 += sum1) are taken in closed form,
// sum1 + S and sum2 + n sum1 + sum of (n - i) w_i, the same integers (mod 2^32, as HDF5's
// uint32 arithmetic) without the chain of dependent additions, so that the loop runs on vector
// registers (MocapTargetClones.h): it checks every chunk a take file is read from.
MOCAP_TARGET_CLONES std::uint32_t Fletcher32(const unsigned char* data, std::size_t bytes)
{
  std::size_t words = bytes / 2;
  std::uint32_t sum1 = 0;
  std::uint32_t sum2 = 0;
  while (words)
  {
    const std::uint32_t block = static_cast<std::uint32_t>(words > 360 ? 360 : words);
    words -= block;
    std::uint32_t plain = 0;
    std::uint32_t weighted = 0;
    for (std::uint32_t i = 0; i < block; ++i)
    {
      const std::uint32_t word = (static_cast<std::uint32_t>(data[2 * i]) << 8) | data[2 * i + 1];
      plain += word;
      weighted += (block - i) * word;
    }
    data += 2 * static_cast<std::size_t>(block);
    sum2 += block * sum1 + weighted;
    sum1 += plain;
    sum1 = (sum1 & 0xffff) + (sum1 >> 16);
    sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  }
  if (bytes % 2)
  {
    sum1 += static_cast<std::uint32_t>(*data << 8);
    sum2 += sum1;
    sum1 = (sum1 & 0xffff) + (sum1 >> 16);
    sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  }
  sum1 = (sum1 & 0xffff) + (sum1 >> 16);
  sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  return (sum2 << 16) | sum1;
}

// One chunk through shuffle, deflate (zlib's compress2, as H5Z_filter_deflate) and Fletcher-32
// (checksum of the deflated bytes, appended little-endian).
bool FilterChunk(const unsigned char* raw, std::size_t bytes, std::size_t element, int level,
                 std::vector<unsigned char>& shuffled, std::vector<unsigned char>& out)
{
  shuffled.resize(bytes);
  const std::size_t count = bytes / element;
  for (std::size_t b = 0; b < element; ++b)
  {
    unsigned char* to = shuffled.data() + b * count;
    const unsigned char* from = raw + b;
    for (std::size_t i = 0; i < count; ++i, from += element)
    {
      to[i] = *from;
    }
  }
  uLongf packed = compressBound(static_cast<uLong>(bytes));
  out.resize(packed + 4);
  if (compress2(out.data(), &packed, shuffled.data(), static_cast<uLong>(bytes), level) != Z_OK)
  {
    return false;
  }
  const std::uint32_t sum = Fletcher32(out.data(), packed);
  for (int k = 0; k < 4; ++k)
  {
    out[packed + k] = static_cast<unsigned char>(sum >> (8 * k));
  }
  out.resize(packed + 4);
  return true;
}

bool WriteFilteredChunks(Id dataset, Id dcpl, const void* data, std::uint64_t rows,
                         std::uint64_t columns, std::size_t element, int level)
{
  hsize_t chunk[2] = { 0, 0 };
  if (H5Pget_chunk(dcpl, 2, chunk) != 2 || chunk[1] != columns || H5Pget_nfilters(dcpl) != 3)
  {
    return false;
  }
  const std::uint64_t chunkRows = chunk[0];
  const std::size_t rowBytes = static_cast<std::size_t>(columns) * element;
  const std::size_t chunkBytes = static_cast<std::size_t>(chunkRows) * rowBytes;
  const std::uint64_t chunks = (rows + chunkRows - 1) / chunkRows;
  const int threads = DefaultThreads();
  const auto* bytes = static_cast<const unsigned char*>(data);

  // Batches of a few chunks per thread bound the memory held by compressed chunks.
  const std::uint64_t batch = 4 * threads;
  std::vector<std::vector<unsigned char>> packed(batch);
  std::vector<char> ok(batch);
  for (std::uint64_t first = 0; first < chunks; first += batch)
  {
    const std::uint64_t last = std::min(chunks, first + batch);
    ParallelRanges(last - first, threads,
                   [&](int, std::size_t low, std::size_t high)
                   {
                     std::vector<unsigned char> shuffled;
                     std::vector<unsigned char> edge;
                     for (std::uint64_t c = first + low; c < first + high; ++c)
                     {
                       const std::uint64_t begin = c * chunkRows;
                       const std::size_t have =
                         static_cast<std::size_t>(std::min(chunkRows, rows - begin)) * rowBytes;
                       const unsigned char* raw = bytes + begin * rowBytes;
                       if (have < chunkBytes)
                       {
                         // HDF5 stores an edge chunk at full size; the rows past the dataset are
                         // zero.
                         edge.assign(chunkBytes, 0);
                         std::memcpy(edge.data(), raw, have);
                         raw = edge.data();
                       }
                       ok[c - first] =
                         FilterChunk(raw, chunkBytes, element, level, shuffled, packed[c - first]);
                     }
                   });
    for (std::uint64_t c = first; c < last; ++c)
    {
      const hsize_t offset[2] = { c * chunkRows, 0 };
      std::vector<unsigned char>& chunkData = packed[c - first];
      if (!ok[c - first] ||
          H5Dwrite_chunk(dataset, H5P_DEFAULT, 0, offset, chunkData.size(), chunkData.data()) < 0)
      {
        return false;
      }
    }
  }
  return true;
}

Handle DatasetCreationList(std::uint64_t rows, std::uint64_t columns, std::size_t elementSize,
                           const StorageOptions& o, bool shuffle)
{
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  // No modification times in object headers: the same take makes the same bytes.
  H5Pset_obj_track_times(dcpl.Get(), false);
  if (!dcpl.Valid() || rows == 0 || columns == 0)
  {
    return dcpl; // an empty dataset stays contiguous: HDF5 chunks must not be empty
  }
  std::uint64_t chunkRows = o.ChunkRows == 0 ? rows : std::min<std::uint64_t>(o.ChunkRows, rows);
  const std::uint64_t rowBytes = std::max<std::uint64_t>(1, columns * elementSize);
  chunkRows = std::max<std::uint64_t>(1, std::min(chunkRows, MaximumChunkBytes / rowBytes));
  const hsize_t chunk[2] = { chunkRows, columns };
  H5Pset_chunk(dcpl.Get(), 2, chunk);
  if (shuffle)
  {
    // Numbers only: HDF5 needs a fill value for variable-length types.
    H5Pset_fill_time(dcpl.Get(), H5D_FILL_TIME_NEVER);
  }
  if (o.CompressionLevel > 0)
  {
    if (shuffle)
    {
      H5Pset_shuffle(dcpl.Get());
    }
    H5Pset_deflate(dcpl.Get(), static_cast<unsigned>(std::min(o.CompressionLevel, 9)));
  }
  // A checksum per chunk: damaged data is an error on reading, never silently wrong numbers.
  H5Pset_fletcher32(dcpl.Get());
  return dcpl;
}
} // namespace

Handle::Handle(Id id)
  : Value(id)
{
}

Handle::~Handle()
{
  this->Reset();
}

Handle::Handle(Handle&& other) noexcept
  : Value(other.Value)
{
  other.Value = -1;
}

Handle& Handle::operator=(Handle&& other) noexcept
{
  if (this != &other)
  {
    this->Reset(other.Value);
    other.Value = -1;
  }
  return *this;
}

void Handle::Reset(Id id)
{
  if (this->Value >= 0)
  {
    ErrorScope quiet;
    switch (H5Iget_type(this->Value))
    {
      case H5I_FILE:
        H5Fclose(this->Value);
        break;
      case H5I_GROUP:
        H5Gclose(this->Value);
        break;
      case H5I_DATASET:
        H5Dclose(this->Value);
        break;
      case H5I_DATASPACE:
        H5Sclose(this->Value);
        break;
      case H5I_DATATYPE:
        H5Tclose(this->Value);
        break;
      case H5I_ATTR:
        H5Aclose(this->Value);
        break;
      case H5I_GENPROP_LST:
        H5Pclose(this->Value);
        break;
      default:
        break;
    }
  }
  this->Value = id;
}

ErrorScope::ErrorScope()
{
  H5E_auto2_t function = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &function, &data);
  this->OldFunction = reinterpret_cast<void*>(function);
  this->OldData = data;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorScope::~ErrorScope()
{
  H5Eset_auto2(H5E_DEFAULT, reinterpret_cast<H5E_auto2_t>(this->OldFunction), this->OldData);
}

std::string ErrorScope::Message()
{
  std::vector<std::string> messages;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, CollectError, &messages);
  H5Eclear2(H5E_DEFAULT);
  if (messages.empty())
  {
    return std::string();
  }
  if (messages.size() == 1 || messages.front() == messages.back())
  {
    return messages.front();
  }
  return messages.front() + ": " + messages.back();
}

Id NativeTypeForVTK(int vtkType)
{
  switch (vtkType)
  {
    case VTK_BIT:
    case VTK_UNSIGNED_CHAR:
      return H5T_NATIVE_UCHAR;
    case VTK_CHAR:
      return H5T_NATIVE_CHAR;
    case VTK_SIGNED_CHAR:
      return H5T_NATIVE_SCHAR;
    case VTK_SHORT:
      return H5T_NATIVE_SHORT;
    case VTK_UNSIGNED_SHORT:
      return H5T_NATIVE_USHORT;
    case VTK_INT:
      return H5T_NATIVE_INT;
    case VTK_UNSIGNED_INT:
      return H5T_NATIVE_UINT;
    case VTK_LONG:
      return H5T_NATIVE_LONG;
    case VTK_UNSIGNED_LONG:
      return H5T_NATIVE_ULONG;
    case VTK_LONG_LONG:
      return H5T_NATIVE_LLONG;
    case VTK_UNSIGNED_LONG_LONG:
      return H5T_NATIVE_ULLONG;
    case VTK_ID_TYPE:
      return sizeof(vtkIdType) == 8 ? H5T_NATIVE_INT64 : H5T_NATIVE_INT32;
    case VTK_FLOAT:
      return H5T_NATIVE_FLOAT;
    case VTK_DOUBLE:
      return H5T_NATIVE_DOUBLE;
    default:
      return -1;
  }
}

std::size_t ElementSizeForVTK(int vtkType)
{
  const Id type = NativeTypeForVTK(vtkType);
  return type < 0 ? 0 : H5Tget_size(type);
}

bool ParseVersion(const std::string& text, int& major, int& minor)
{
  const std::size_t dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 >= text.size() || dot > 6 ||
      text.size() - dot - 1 > 6)
  {
    return false;
  }
  auto digits = [](const std::string& s)
  {
    return !s.empty() &&
      std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string a = text.substr(0, dot);
  const std::string b = text.substr(dot + 1);
  if (!digits(a) || !digits(b))
  {
    return false;
  }
  major = std::stoi(a);
  minor = std::stoi(b);
  return true;
}

bool IsValidLinkName(const std::string& name)
{
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
    name.find('\0') == std::string::npos;
}

bool HasAttribute(Id object, const char* name)
{
  ErrorScope quiet;
  return H5Aexists(object, name) > 0;
}

bool WriteStringAttribute(Id object, const char* name, const std::string& value, std::string& error)
{
  ErrorScope quiet;
  if (!RemoveAttributeIfPresent(object, name, error))
  {
    return false;
  }
  Handle type = FixedStringType(value.size());
  Handle space = ScalarSpace();
  Handle attribute(H5Acreate2(object, name, type.Get(), space.Get(), H5P_DEFAULT, H5P_DEFAULT));
  std::vector<char> text(std::max<std::size_t>(value.size(), 1), '\0');
  std::copy(value.begin(), value.end(), text.begin());
  if (!attribute.Valid() || H5Awrite(attribute.Get(), type.Get(), text.data()) < 0)
  {
    error = WithCause(std::string("cannot write attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool WriteStringListAttribute(Id object, const char* name, const std::vector<std::string>& values,
                              std::string& error)
{
  ErrorScope quiet;
  if (!RemoveAttributeIfPresent(object, name, error))
  {
    return false;
  }
  const std::size_t width = MaximumLength(values);
  Handle type = FixedStringType(width);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr));
  Handle attribute(H5Acreate2(object, name, type.Get(), space.Get(), H5P_DEFAULT, H5P_DEFAULT));
  std::vector<char> texts(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    std::copy(values[i].begin(), values[i].end(), texts.begin() + i * width);
  }
  if (!attribute.Valid() || (n > 0 && H5Awrite(attribute.Get(), type.Get(), texts.data()) < 0))
  {
    error = WithCause(std::string("cannot write attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool WriteInt64Attribute(Id object, const char* name, std::int64_t value, std::string& error)
{
  ErrorScope quiet;
  if (!RemoveAttributeIfPresent(object, name, error))
  {
    return false;
  }
  Handle space = ScalarSpace();
  Handle attribute(H5Acreate2(object, name, H5T_STD_I64LE, space.Get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.Valid() || H5Awrite(attribute.Get(), H5T_NATIVE_INT64, &value) < 0)
  {
    error = WithCause(std::string("cannot write attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool WriteDoubleAttribute(Id object, const char* name, double value, std::string& error)
{
  ErrorScope quiet;
  if (!RemoveAttributeIfPresent(object, name, error))
  {
    return false;
  }
  Handle space = ScalarSpace();
  Handle attribute(H5Acreate2(object, name, H5T_IEEE_F64LE, space.Get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.Valid() || H5Awrite(attribute.Get(), H5T_NATIVE_DOUBLE, &value) < 0)
  {
    error = WithCause(std::string("cannot write attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool ReadStringListAttribute(Id object, const char* name, std::vector<std::string>& values,
                             std::string& error)
{
  ErrorScope quiet;
  values.clear();
  if (H5Aexists(object, name) <= 0)
  {
    error = std::string("attribute ") + Quote(name) + " is missing";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT));
  Handle type(attribute.Valid() ? H5Aget_type(attribute.Get()) : -1);
  Handle space(attribute.Valid() ? H5Aget_space(attribute.Get()) : -1);
  if (!type.Valid() || !space.Valid() || H5Tget_class(type.Get()) != H5T_STRING)
  {
    error = WithCause(std::string("attribute ") + Quote(name) + " is not a string");
    return false;
  }
  const hssize_t count = AttributeValues(attribute.Get());
  if (count < 0 || static_cast<hsize_t>(count) > MaximumAttributeValues)
  {
    error = std::string("attribute ") + Quote(name) + " declares an implausible size";
    return false;
  }
  const hid_t attr = attribute.Get();
  std::string why;
  if (!ReadStrings(type.Get(), static_cast<std::size_t>(count), values, why,
                   [attr](hid_t memType, void* buffer) { return H5Aread(attr, memType, buffer); }))
  {
    error = std::string("attribute ") + Quote(name) + " " + why;
    return false;
  }
  return true;
}

bool ReadStringAttribute(Id object, const char* name, std::string& value, std::string& error)
{
  std::vector<std::string> values;
  if (!ReadStringListAttribute(object, name, values, error))
  {
    return false;
  }
  if (values.size() != 1)
  {
    error = std::string("attribute ") + Quote(name) + " holds " + std::to_string(values.size()) +
      " strings instead of one";
    return false;
  }
  value = values[0];
  return true;
}

bool ReadInt64Attribute(Id object, const char* name, std::int64_t& value, std::string& error)
{
  ErrorScope quiet;
  if (H5Aexists(object, name) <= 0)
  {
    error = std::string("attribute ") + Quote(name) + " is missing";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT));
  Handle type(attribute.Valid() ? H5Aget_type(attribute.Get()) : -1);
  if (!type.Valid() || H5Tget_class(type.Get()) != H5T_INTEGER ||
      AttributeValues(attribute.Get()) != 1)
  {
    error = std::string("attribute ") + Quote(name) + " is not one integer";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  if (H5Aread(attribute.Get(), H5T_NATIVE_INT64, &value) < 0)
  {
    error = WithCause(std::string("cannot read attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool WriteInt64ListAttribute(
  Id object, const char* name, const std::vector<std::int64_t>& values, std::string& error)
{
  ErrorScope quiet;
  if (!RemoveAttributeIfPresent(object, name, error))
  {
    return false;
  }
  const hsize_t count = values.size();
  Handle space(H5Screate_simple(1, &count, nullptr));
  Handle attribute(H5Acreate2(object, name, H5T_STD_I64LE, space.Get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.Valid() ||
    (count > 0 && H5Awrite(attribute.Get(), H5T_NATIVE_INT64, values.data()) < 0))
  {
    error = WithCause(std::string("cannot write attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool ReadInt64ListAttribute(Id object, const char* name, std::vector<std::int64_t>& values,
  std::size_t maximumCount, std::string& error)
{
  ErrorScope quiet;
  values.clear();
  if (H5Aexists(object, name) <= 0)
  {
    error = std::string("attribute ") + Quote(name) + " is missing";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT));
  Handle type(attribute.Valid() ? H5Aget_type(attribute.Get()) : -1);
  const hssize_t count = attribute.Valid() ? AttributeValues(attribute.Get()) : -1;
  if (!type.Valid() || H5Tget_class(type.Get()) != H5T_INTEGER || count < 0 ||
    static_cast<std::size_t>(count) > maximumCount)
  {
    error = std::string("attribute ") + Quote(name) + " is not a list of at most " +
      std::to_string(maximumCount) + " integers";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  values.resize(static_cast<std::size_t>(count));
  if (count > 0 && H5Aread(attribute.Get(), H5T_NATIVE_INT64, values.data()) < 0)
  {
    values.clear();
    error = WithCause(std::string("cannot read attribute ") + Quote(name));
    return false;
  }
  return true;
}

bool ReadDoubleAttribute(Id object, const char* name, double& value, std::string& error)
{
  ErrorScope quiet;
  if (H5Aexists(object, name) <= 0)
  {
    error = std::string("attribute ") + Quote(name) + " is missing";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT));
  Handle type(attribute.Valid() ? H5Aget_type(attribute.Get()) : -1);
  if (!type.Valid() || H5Tget_class(type.Get()) != H5T_FLOAT ||
    AttributeValues(attribute.Get()) != 1 ||
    H5Aread(attribute.Get(), H5T_NATIVE_DOUBLE, &value) < 0)
  {
    error = std::string("attribute ") + Quote(name) + " is not one number";
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  return true;
}

namespace
{
// 10^k, exact as doubles for k <= 22.
constexpr double DecimalPowers[MaximumDecimalExponent + 1] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5,
  1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15 };
// |q| stays below 2^52: q and 2q are exact in a double and an int64.
constexpr double DecimalLimit = 4503599627370496.0;

// Is v exactly q / 10^k for an integer q (as the division rounds it)? q in `q`.
inline bool ExactAt(double v, int k, double& q)
{
  const double scaled = v * DecimalPowers[k];
  if (!(std::fabs(scaled) < DecimalLimit))
  {
    return false;
  }
  q = std::nearbyint(scaled);
  return q / DecimalPowers[k] == v;
}

// |s| stays below 2^53 for a good file (q below 2^52).
constexpr std::uint64_t DecimalSumBound = std::uint64_t(1) << 53;

// One row of a decimal dataset: the running sums advance by the row's differences and each
// becomes its double, s / 2 / 10^k, or -0.0 for the sign-of-zero code s = 1. Branch-free so
// that the compiler runs it on vector registers: s / 2 goes to a double exactly in two halves
// (high and low 32 bits, each by the magic-number trick, summed exactly since |s / 2| < 2^52).
// Returns nonzero when a sum leaves the encoding (a damaged file).
template <typename T>
MOCAP_INLINE_INTO_CLONES std::uint64_t DecodeDecimalRowBody(
  const T* __restrict from, std::size_t width, std::uint64_t* __restrict running,
  const double* __restrict scale, double* __restrict to)
{
  std::uint64_t bad = 0;
  for (std::size_t c = 0; c < width; ++c)
  {
    const std::uint64_t u =
      running[c] + static_cast<std::uint64_t>(static_cast<std::int64_t>(from[c]));
    running[c] = u;
    const std::uint64_t odd = u & 1;
    // Odd sums other than 1, and sums of 2^53 or more either way, are not the encoder's.
    bad |= (odd & static_cast<std::uint64_t>(u != 1)) |
      static_cast<std::uint64_t>(u + (DecimalSumBound - 1) > 2 * DecimalSumBound - 2);
    const std::int64_t half = static_cast<std::int64_t>(u) >> 1; // s / 2 for even s
    const std::uint64_t high = static_cast<std::uint64_t>(half >> 32);
    const std::uint64_t low = static_cast<std::uint64_t>(half) & 0xffffffffu;
    double highValue, lowValue;
    const std::uint64_t highBits = 0x4338000000000000u + high; // 1.5 * 2^52 + high
    const std::uint64_t lowBits = 0x4330000000000000u | low;   // 2^52 + low
    std::memcpy(&highValue, &highBits, sizeof highValue);
    std::memcpy(&lowValue, &lowBits, sizeof lowValue);
    const double value =
      ((highValue - 0x1.8p52) * 4294967296.0 + (lowValue - 0x1p52)) / scale[c];
    // odd ? -0.0 : value, as bits (a select the compiler keeps branch-free).
    std::uint64_t valueBits;
    std::memcpy(&valueBits, &value, sizeof valueBits);
    const std::uint64_t negativeZero = std::uint64_t(1) << 63;
    valueBits = (valueBits & (odd - 1)) | (negativeZero & (0 - odd));
    std::memcpy(to + c, &valueBits, sizeof valueBits);
  }
  return bad;
}

MOCAP_TARGET_CLONES std::uint64_t DecodeDecimalRow(const std::int32_t* from, std::size_t width,
  std::uint64_t* running, const double* scale, double* to)
{
  return DecodeDecimalRowBody(from, width, running, scale, to);
}

MOCAP_TARGET_CLONES std::uint64_t DecodeDecimalRow(const std::int64_t* from, std::size_t width,
  std::uint64_t* running, const double* scale, double* to)
{
  return DecodeDecimalRowBody(from, width, running, scale, to);
}

template <typename T>
bool DecodeDecimalT(const T* deltas, std::uint64_t rows, std::uint64_t columns,
  const std::vector<std::int64_t>& exponents, double* out, int threads, std::string& error)
{
  if (exponents.size() != columns)
  {
    error = "the decimal encoding has " + std::to_string(exponents.size()) +
      " exponents for " + std::to_string(columns) + " columns";
    return false;
  }
  for (std::int64_t k : exponents)
  {
    if (k < 0 || k > MaximumDecimalExponent)
    {
      error = "the decimal encoding has exponent " + std::to_string(k) + " (expected 0 to " +
        std::to_string(MaximumDecimalExponent) + ")";
      return false;
    }
  }
  // Split by columns: each column's running sum runs down all its rows.
  threads = std::max(1, std::min<int>(threads, static_cast<int>(columns)));
  if (rows * columns < (1u << 16))
  {
    threads = 1;
  }
  std::atomic<bool> bad(false);
  ParallelRanges(columns, threads,
    [&](int, std::size_t begin, std::size_t end)
    {
      const std::size_t width = end - begin;
      std::vector<std::uint64_t> running(width, 0); // unsigned: no overflow on damaged data
      std::vector<double> scale(width);
      for (std::size_t c = 0; c < width; ++c)
      {
        scale[c] = DecimalPowers[exponents[begin + c]];
      }
      std::uint64_t damaged = 0;
      for (std::uint64_t r = 0; r < rows; ++r)
      {
        damaged |= DecodeDecimalRow(deltas + r * columns + begin, width, running.data(),
          scale.data(), out + r * columns + begin);
      }
      if (damaged)
      {
        bad = true;
      }
    });
  if (bad)
  {
    error = "the decimal-encoded values leave the encoding's range (the file is damaged)";
    return false;
  }
  return true;
}
} // namespace

bool EncodeDecimal(
  const double* values, std::uint64_t rows, std::uint64_t columns, DecimalEncoding& out)
{
  out = DecimalEncoding();
  if (rows == 0 || columns == 0)
  {
    return false;
  }
  // Pass 1: the fewest decimals of each column. A value exact at k decimals is exact at any
  // larger k (q * 10^(k'-k) / 10^k' is the same real number, rounded the same way), so each
  // value is first tried at the column's count so far.
  std::vector<int> decimals(columns, 0);
  double q = 0.0;
  for (std::uint64_t r = 0; r < rows; ++r)
  {
    const double* row = values + r * columns;
    for (std::uint64_t c = 0; c < columns; ++c)
    {
      const double v = row[c];
      if (v == 0.0)
      {
        continue;
      }
      int k = decimals[c];
      while (k <= MaximumDecimalExponent && !ExactAt(v, k, q))
      {
        ++k;
      }
      if (k > MaximumDecimalExponent)
      {
        return false;
      }
      decimals[c] = k;
    }
  }
  // Pass 2: s = 2q (1 for -0.0), checked value by value, and its differences along columns.
  out.Deltas.resize(static_cast<std::size_t>(rows * columns));
  std::vector<std::int64_t> previous(columns, 0);
  for (std::uint64_t r = 0; r < rows; ++r)
  {
    const double* row = values + r * columns;
    std::int64_t* to = out.Deltas.data() + r * columns;
    for (std::uint64_t c = 0; c < columns; ++c)
    {
      const double v = row[c];
      std::int64_t s = 0;
      if (v == 0.0)
      {
        s = std::signbit(v) ? 1 : 0;
      }
      else if (ExactAt(v, decimals[c], q))
      {
        s = 2 * static_cast<std::int64_t>(q);
      }
      else
      {
        out = DecimalEncoding();
        return false;
      }
      const std::int64_t d = s - previous[c];
      previous[c] = s;
      to[c] = d;
      if (d < std::numeric_limits<std::int32_t>::min() ||
        d > std::numeric_limits<std::int32_t>::max())
      {
        out.FitsInt32 = false;
      }
    }
  }
  out.Exponents.assign(decimals.begin(), decimals.end());
  return true;
}

bool DecodeDecimal(const std::int32_t* deltas, std::uint64_t rows, std::uint64_t columns,
  const std::vector<std::int64_t>& exponents, double* out, int threads, std::string& error)
{
  return DecodeDecimalT(deltas, rows, columns, exponents, out, threads, error);
}

bool DecodeDecimal(const std::int64_t* deltas, std::uint64_t rows, std::uint64_t columns,
  const std::vector<std::int64_t>& exponents, double* out, int threads, std::string& error)
{
  return DecodeDecimalT(deltas, rows, columns, exponents, out, threads, error);
}

Handle WriteNumericDataset(Id group, const std::string& name, Id nativeType, const void* data,
                           std::uint64_t rows, std::uint64_t columns, const StorageOptions& options,
                           std::string& error)
{
  ErrorScope quiet;
  const hsize_t dims[2] = { rows, columns };
  Handle space(H5Screate_simple(2, dims, nullptr));
  Handle dcpl = DatasetCreationList(rows, columns, H5Tget_size(nativeType), options, true);
  Handle dataset(
    H5Dcreate2(group, name.c_str(), nativeType, space.Get(), H5P_DEFAULT, dcpl.Get(), H5P_DEFAULT));
  const std::size_t element = H5Tget_size(nativeType);
  const bool parallel = options.CompressionLevel > 0 && H5Pget_layout(dcpl.Get()) == H5D_CHUNKED &&
    rows * columns * element >= ParallelFilterBytes;
  if (!dataset.Valid() ||
      (rows * columns > 0 &&
       (parallel ? !WriteFilteredChunks(dataset.Get(), dcpl.Get(), data, rows, columns, element,
                                        options.CompressionLevel)
                 : H5Dwrite(dataset.Get(), nativeType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)))
  {
    error = WithCause("cannot write dataset " + Quote(name));
    return Handle();
  }
  return dataset;
}

Handle WriteStringDataset(Id group, const std::string& name, const std::vector<std::string>& values,
                          std::uint64_t columns, const StorageOptions& options, std::string& error)
{
  ErrorScope quiet;
  columns = std::max<std::uint64_t>(columns, 1);
  const hsize_t dims[2] = { values.size() / columns, columns };
  const bool bytes =
    std::any_of(values.begin(), values.end(),
                [](const std::string& s) { return s.find('\0') != std::string::npos; });
  const std::size_t width = MaximumLength(values);
  Handle type = bytes ? ByteStringType(width) : FixedStringType(width);
  const std::size_t element = H5Tget_size(type.Get());
  Handle space(H5Screate_simple(2, dims, nullptr));
  Handle dcpl = DatasetCreationList(dims[0], dims[1], element, options, false);
  Handle dataset(
    H5Dcreate2(group, name.c_str(), type.Get(), space.Get(), H5P_DEFAULT, dcpl.Get(), H5P_DEFAULT));
  herr_t status = dataset.Valid() ? 0 : -1;
  if (status >= 0 && !values.empty())
  {
    std::vector<char> buffer(values.size() * element, '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      char* p = buffer.data() + i * element;
      if (bytes)
      {
        const std::int64_t length = static_cast<std::int64_t>(values[i].size());
        std::memcpy(p, &length, sizeof length);
        p += 8;
      }
      std::memcpy(p, values[i].data(), values[i].size());
    }
    status = H5Dwrite(dataset.Get(), type.Get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data());
  }
  if (status < 0)
  {
    error = WithCause("cannot write dataset " + Quote(name));
    return Handle();
  }
  if (bytes && !WriteStringAttribute(dataset.Get(), "encoding", "bytes", error))
  {
    return Handle();
  }
  return dataset;
}

Handle OpenDataset(Id group, const std::string& name, DatasetShape& shape, std::string& error)
{
  ErrorScope quiet;
  shape = DatasetShape();
  const htri_t exists = H5Lexists(group, name.c_str(), H5P_DEFAULT);
  if (exists <= 0)
  {
    H5Eclear2(H5E_DEFAULT);
    error = "dataset " + Quote(name) + " is missing";
    return Handle();
  }
  H5O_info_t info;
  if (H5Oget_info_by_name(group, name.c_str(), &info, H5P_DEFAULT) < 0 ||
      info.type != H5O_TYPE_DATASET)
  {
    H5Eclear2(H5E_DEFAULT);
    error = Quote(name) + " is not a dataset";
    return Handle();
  }
  Handle dataset(H5Dopen2(group, name.c_str(), H5P_DEFAULT));
  Handle space(dataset.Valid() ? H5Dget_space(dataset.Get()) : -1);
  Handle type(dataset.Valid() ? H5Dget_type(dataset.Get()) : -1);
  if (!dataset.Valid() || !space.Valid() || !type.Valid())
  {
    error = WithCause("cannot open dataset " + Quote(name));
    return Handle();
  }
  // This format writes chunked datasets, and contiguous ones only when empty; a compact or
  // non-empty contiguous layout means a damaged (or foreign) file, and HDF5 1.10 trusts the
  // sizes in those layouts too much to read them safely.
  Handle dcpl(H5Dget_create_plist(dataset.Get()));
  const H5D_layout_t layout = dcpl.Valid() ? H5Pget_layout(dcpl.Get()) : H5D_LAYOUT_ERROR;
  const hssize_t elements = H5Sget_simple_extent_npoints(space.Get());
  if (layout != H5D_CHUNKED && !(layout == H5D_CONTIGUOUS && elements == 0))
  {
    H5Eclear2(H5E_DEFAULT);
    error = "dataset " + Quote(name) + " has a storage layout this format does not write " +
      "(the file is damaged or was not written by MocapVTK)";
    return Handle();
  }
  const int rank = H5Sget_simple_extent_ndims(space.Get());
  hsize_t dims[2] = { 0, 1 };
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.Get(), dims, nullptr) < 0)
  {
    H5Eclear2(H5E_DEFAULT);
    error = "dataset " + Quote(name) + " has rank " + std::to_string(rank) + " (expected 1 or 2)";
    return Handle();
  }
  shape.Rows = dims[0];
  shape.Columns = rank == 2 ? dims[1] : 1;
  shape.TypeSize = H5Tget_size(type.Get());
  switch (H5Tget_class(type.Get()))
  {
    case H5T_INTEGER:
      shape.TypeClass = DatasetShape::Integer;
      shape.Signed = H5Tget_sign(type.Get()) == H5T_SGN_2;
      break;
    case H5T_FLOAT:
      shape.TypeClass = DatasetShape::Float;
      shape.Signed = true;
      break;
    case H5T_STRING:
      shape.TypeClass = DatasetShape::String;
      break;
    case H5T_COMPOUND:
    {
      // The byte-string encoding: {int64 length; fixed string bytes}.
      const bool pair = H5Tget_nmembers(type.Get()) == 2 &&
        H5Tget_member_index(type.Get(), "length") == 0 &&
        H5Tget_member_index(type.Get(), "bytes") == 1 &&
        H5Tget_member_class(type.Get(), 0) == H5T_INTEGER &&
        H5Tget_member_class(type.Get(), 1) == H5T_STRING;
      H5Eclear2(H5E_DEFAULT);
      shape.TypeClass = pair ? DatasetShape::Bytes : DatasetShape::Other;
      break;
    }
    default:
      shape.TypeClass = DatasetShape::Other;
      break;
  }

  // Check what the dataset declares against what the file holds for it, before anyone
  // allocates rows x columns elements.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t elementBytes = std::max<std::size_t>(shape.TypeSize, 1);
  if (shape.Columns != 0 && shape.Rows > limit / shape.Columns / elementBytes)
  {
    error = "dataset " + Quote(name) + " declares " + std::to_string(shape.Rows) + " x " +
      std::to_string(shape.Columns) + " elements, which overflows";
    return Handle();
  }
  const std::uint64_t declared = shape.Rows * shape.Columns * elementBytes;
  const std::uint64_t stored = H5Dget_storage_size(dataset.Get());
  if (declared > 0 &&
      (stored == 0 ||
       (stored < limit / MaximumExpansion &&
        declared > stored * MaximumExpansion + ExpansionSlack)))
  {
    error = "dataset " + Quote(name) + " declares " + std::to_string(shape.Rows) + " x " +
      std::to_string(shape.Columns) + " elements (" + std::to_string(declared) +
      " bytes) but the file stores only " + std::to_string(stored) + " bytes for it";
    return Handle();
  }
  return dataset;
}

namespace
{
// The reverse of WriteFilteredChunks: large datasets stored with exactly the writer's pipeline
// (shuffle, deflate, Fletcher-32, or Fletcher-32 alone for undeflated ones; file type = memory
// type) are read chunk by chunk with H5Dread_chunk and verified, inflated and unshuffled on all
// cores. Rows [firstRow, firstRow + rowCount) go to `out` (rowCount = 0: to the end); firstRow
// must be a multiple of the chunk rows. Returns 1 when done, 0 to let H5Dread do it (any other
// layout or range), -1 on a damaged chunk (with `error`).
int ReadFilteredChunks(Id dataset, Id nativeType, void* out, int threads, std::string& error,
  std::uint64_t firstRow = 0, std::uint64_t rowCount = 0)
{
  Handle space(H5Dget_space(dataset));
  Handle dcpl(H5Dget_create_plist(dataset));
  Handle fileType(H5Dget_type(dataset));
  hsize_t dims[2] = { 0, 0 };
  hsize_t chunk[2] = { 0, 0 };
  if (!space.Valid() || !dcpl.Valid() || !fileType.Valid() ||
      H5Sget_simple_extent_ndims(space.Get()) != 2 ||
      H5Sget_simple_extent_dims(space.Get(), dims, nullptr) != 2 ||
      H5Pget_layout(dcpl.Get()) != H5D_CHUNKED || H5Pget_chunk(dcpl.Get(), 2, chunk) != 2 ||
      chunk[1] != dims[1] || chunk[0] == 0 || H5Tequal(fileType.Get(), nativeType) <= 0)
  {
    return 0;
  }
  const int filters = H5Pget_nfilters(dcpl.Get());
  const bool deflated = filters == 3;
  if (filters != 3 && filters != 1)
  {
    return 0;
  }
  const H5Z_filter_t pipeline[3] = { H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE,
                                     H5Z_FILTER_FLETCHER32 };
  const H5Z_filter_t* expected = deflated ? pipeline : pipeline + 2;
  for (int f = 0; f < filters; ++f)
  {
    unsigned flags = 0;
    std::size_t values = 0;
    if (H5Pget_filter2(dcpl.Get(), static_cast<unsigned>(f), &flags, &values, nullptr, 0, nullptr,
          nullptr) != expected[f])
    {
      return 0;
    }
  }
  const std::size_t element = H5Tget_size(nativeType);
  const std::size_t rowBytes = static_cast<std::size_t>(dims[1]) * element;
  const std::size_t chunkBytes = static_cast<std::size_t>(chunk[0]) * rowBytes;
  if (element == 0 || dims[0] * rowBytes < ParallelFilterBytes || chunkBytes > MaximumChunkBytes)
  {
    return 0;
  }
  if (firstRow % chunk[0] != 0 || firstRow >= dims[0] ||
    (rowCount > 0 && rowCount > dims[0] - firstRow))
  {
    return 0;
  }
  // `rows`: the end of the range (rows past it in its last chunk are not stored).
  const std::uint64_t rows = rowCount > 0 ? firstRow + rowCount : dims[0];
  const std::uint64_t chunks = (rows + chunk[0] - 1) / chunk[0];
  const std::size_t largestStored =
    (deflated ? compressBound(static_cast<uLong>(chunkBytes)) : chunkBytes) + 4;
  threads = threads > 0 ? threads : DefaultThreads();
  auto* bytes = static_cast<unsigned char*>(out);

  const std::uint64_t batch = 4 * threads;
  std::vector<std::vector<unsigned char>> stored(batch);
  std::vector<std::string> problems(batch);
  // One inflate buffer per thread for all batches (fresh ones cost page faults and zeroing).
  std::vector<std::vector<unsigned char>> inflated(static_cast<std::size_t>(threads));
  for (std::uint64_t first = firstRow / chunk[0]; first < chunks; first += batch)
  {
    const std::uint64_t last = std::min(chunks, first + batch);
    for (std::uint64_t c = first; c < last; ++c)
    {
      const hsize_t offset[2] = { c * chunk[0], 0 };
      hsize_t size = 0;
      std::uint32_t mask = 0;
      std::vector<unsigned char>& raw = stored[c - first];
      if (H5Dget_chunk_storage_size(dataset, offset, &size) < 0 || size < 4 || size > largestStored)
      {
        return 0; // not allocated or not ours: H5Dread knows what to do (or says what is wrong)
      }
      raw.resize(size);
      if (H5Dread_chunk(dataset, H5P_DEFAULT, offset, &mask, raw.data()) < 0 || mask != 0)
      {
        return 0;
      }
    }
    ParallelRanges(last - first, threads,
                   [&](int range, std::size_t low, std::size_t high)
                   {
                     std::vector<unsigned char>& shuffled = inflated[range];
                     shuffled.resize(chunkBytes);
                     for (std::uint64_t c = first + low; c < first + high; ++c)
                     {
                       std::vector<unsigned char>& raw = stored[c - first];
                       const std::size_t packed = raw.size() - 4;
                       std::uint32_t sum = 0;
                       for (int k = 0; k < 4; ++k)
                       {
                         sum |= static_cast<std::uint32_t>(raw[packed + k]) << (8 * k);
                       }
                       uLongf length = static_cast<uLongf>(chunkBytes);
                       if (Fletcher32(raw.data(), packed) != sum)
                       {
                         problems[c - first] = "chunk " + std::to_string(c) + " fails its checksum";
                         continue;
                       }
                       const std::uint64_t begin = c * chunk[0];
                       const std::size_t keepBytes =
                         static_cast<std::size_t>(std::min<std::uint64_t>(chunk[0], rows - begin)) *
                         rowBytes;
                       unsigned char* to = bytes + (begin - firstRow) * rowBytes;
                       if (!deflated)
                       {
                         if (packed != chunkBytes)
                         {
                           problems[c - first] = "chunk " + std::to_string(c) + " has " +
                             std::to_string(packed) + " bytes instead of " +
                             std::to_string(chunkBytes);
                           continue;
                         }
                         std::memcpy(to, raw.data(), keepBytes);
                         continue;
                       }
                       if (uncompress(shuffled.data(), &length, raw.data(),
                                      static_cast<uLong>(packed)) != Z_OK ||
                           length != chunkBytes)
                       {
                         problems[c - first] = "chunk " + std::to_string(c) + " does not inflate";
                         continue;
                       }
                       // Unshuffle the rows that lie inside the dataset (an edge chunk is padded).
                       const std::size_t count = chunkBytes / element;
                       const std::size_t keep = keepBytes / element;
                       for (std::size_t b = 0; b < element; ++b)
                       {
                         const unsigned char* from = shuffled.data() + b * count;
                         for (std::size_t i = 0; i < keep; ++i)
                         {
                           to[i * element + b] = from[i];
                         }
                       }
                     }
                   });
    for (std::uint64_t c = first; c < last; ++c)
    {
      if (!problems[c - first].empty())
      {
        error = "damaged dataset: " + problems[c - first];
        return -1;
      }
    }
  }
  return 1;
}
} // namespace

bool ReadNumericDataset(Id dataset, Id nativeType, void* out, std::string& error, int threads)
{
  ErrorScope quiet;
  Handle space(H5Dget_space(dataset));
  if (space.Valid() && H5Sget_simple_extent_npoints(space.Get()) == 0)
  {
    return true;
  }
  const int parallel = ReadFilteredChunks(dataset, nativeType, out, threads, error);
  if (parallel != 0)
  {
    H5Eclear2(H5E_DEFAULT);
    return parallel > 0;
  }
  if (H5Dread(dataset, nativeType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
  {
    error = WithCause("cannot read dataset");
    return false;
  }
  return true;
}

bool ReadNumericRows(Id dataset, Id nativeType, std::uint64_t first, std::uint64_t count,
  void* out, std::string& error, int threads)
{
  ErrorScope quiet;
  if (count == 0)
  {
    return true;
  }
  const int parallel = ReadFilteredChunks(dataset, nativeType, out, threads, error, first, count);
  if (parallel != 0)
  {
    H5Eclear2(H5E_DEFAULT);
    return parallel > 0;
  }
  Handle fileSpace(H5Dget_space(dataset));
  hsize_t dims[2] = { 0, 0 };
  if (!fileSpace.Valid() || H5Sget_simple_extent_ndims(fileSpace.Get()) != 2 ||
    H5Sget_simple_extent_dims(fileSpace.Get(), dims, nullptr) != 2 || first >= dims[0] ||
    count > dims[0] - first)
  {
    error = "cannot read rows " + std::to_string(first) + " to " +
      std::to_string(first + count) + ": not rows of a two-dimensional dataset";
    return false;
  }
  const hsize_t start[2] = { first, 0 };
  const hsize_t size[2] = { count, dims[1] };
  Handle memorySpace(H5Screate_simple(2, size, nullptr));
  if (!memorySpace.Valid() ||
    H5Sselect_hyperslab(fileSpace.Get(), H5S_SELECT_SET, start, nullptr, size, nullptr) < 0 ||
    H5Dread(dataset, nativeType, memorySpace.Get(), fileSpace.Get(), H5P_DEFAULT, out) < 0)
  {
    error = WithCause("cannot read rows " + std::to_string(first) + " to " +
      std::to_string(first + count));
    return false;
  }
  return true;
}

bool ReadStringDataset(Id dataset, const DatasetShape& shape, std::vector<std::string>& values,
                       std::string& error)
{
  ErrorScope quiet;
  values.clear();
  const std::size_t count = static_cast<std::size_t>(shape.Rows * shape.Columns);
  Handle space(H5Dget_space(dataset));
  Handle type(H5Dget_type(dataset));
  if (!space.Valid() || !type.Valid())
  {
    error = WithCause("cannot read dataset");
    return false;
  }
  auto read = [dataset](hid_t memType, void* buffer)
  {
    return H5Dread(dataset, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  };
  if (shape.TypeClass == DatasetShape::String)
  {
    std::string why;
    if (!ReadStrings(type.Get(), count, values, why, read))
    {
      error = "string dataset " + why;
      return false;
    }
    return true;
  }
  if (shape.TypeClass != DatasetShape::Bytes)
  {
    error = "dataset does not hold strings";
    return false;
  }
  Handle fileBytes(H5Tget_member_type(type.Get(), 1));
  if (!fileBytes.Valid() || H5Tis_variable_str(fileBytes.Get()) != 0)
  {
    error = "byte-string dataset has an unusable 'bytes' member";
    return false;
  }
  const std::size_t width = H5Tget_size(fileBytes.Get());
  Handle memType = ByteStringType(width);
  const std::size_t element = H5Tget_size(memType.Get());
  // The storage check bounded rows x columns x the file's element size; ours is the same.
  std::vector<char> buffer(count * element);
  if (count > 0 && read(memType.Get(), buffer.data()) < 0)
  {
    error = WithCause("cannot read byte-string dataset");
    return false;
  }
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const char* p = buffer.data() + i * element;
    std::int64_t length = 0;
    std::memcpy(&length, p, sizeof length);
    if (length < 0 || static_cast<std::uint64_t>(length) > width)
    {
      error = "byte string " + std::to_string(i) + " declares " + std::to_string(length) +
        " bytes in a field of " + std::to_string(width);
      values.clear();
      return false;
    }
    values.emplace_back(p + 8, static_cast<std::size_t>(length));
  }
  return true;
}

bool ListLinks(Id group, std::vector<std::string>& names, std::string& error)
{
  ErrorScope quiet;
  names.clear();
  hsize_t index = 0;
  if (H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, &index, CollectLink, &names) >= 0)
  {
    return true;
  }
  // A group that does not track creation order (written by another tool): list by name.
  H5Eclear2(H5E_DEFAULT);
  names.clear();
  index = 0;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &index, CollectLink, &names) < 0)
  {
    error = WithCause("cannot list the group's members");
    return false;
  }
  return true;
}

Handle FileCreationList()
{
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_obj_track_times(fcpl.Get(), false);
  return fcpl;
}

Handle CreateGroup(Id parent, const std::string& name, std::string& error)
{
  ErrorScope quiet;
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_link_creation_order(gcpl.Get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Pset_obj_track_times(gcpl.Get(), false);
  Handle group(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.Get(), H5P_DEFAULT));
  if (!group.Valid())
  {
    error = WithCause("cannot create group " + Quote(name));
  }
  return group;
}

namespace
{
// Visits every link of the file (H5Lvisit follows hard links only) and stops at the first
// that is not a hard link.
struct LinkCheck
{
  std::string Problem;
  static herr_t Visit(hid_t group, const char* name, const H5L_info_t* info, void* data)
  {
    auto* self = static_cast<LinkCheck*>(data);
    if (info->type == H5L_TYPE_HARD)
    {
      return 0;
    }
    std::string target;
    if (info->type == H5L_TYPE_SOFT || info->type == H5L_TYPE_EXTERNAL)
    {
      std::vector<char> value(std::min<std::size_t>(info->u.val_size, 4096) + 1, '\0');
      if (H5Lget_val(group, name, value.data(), value.size(), H5P_DEFAULT) >= 0)
      {
        if (info->type == H5L_TYPE_SOFT)
        {
          target = std::string(" to ") + Quote(value.data());
        }
        else
        {
          const char* file = nullptr;
          const char* object = nullptr;
          unsigned flags = 0;
          if (H5Lunpack_elink_val(value.data(), value.size(), &flags, &file, &object) >= 0 &&
              file && object)
          {
            target = std::string(" to ") + Quote(std::string(file) + ":" + object);
          }
        }
      }
      H5Eclear2(H5E_DEFAULT);
    }
    const char* kind = info->type == H5L_TYPE_SOFT
      ? "a soft link"
      : (info->type == H5L_TYPE_EXTERNAL ? "an external link" : "a user-defined link");
    self->Problem = std::string("refuses ") + Quote(std::string("/") + name) + ": it is " + kind +
      target + ", and a take file holds its own data in hard-linked objects only";
    return 1; // stop
  }
};
} // namespace

Handle OpenTakeFile(const std::string& path, std::string& version, std::string& error)
{
  ErrorScope quiet;
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    error =
      errno == ENOENT ? "file does not exist" : std::string("cannot stat: ") + std::strerror(errno);
    return Handle();
  }
  if (S_ISDIR(info.st_mode))
  {
    error = "is a directory, not a file";
    return Handle();
  }
  if (!S_ISREG(info.st_mode))
  {
    error = "is not a regular file";
    return Handle();
  }
  if (info.st_size == 0)
  {
    error = "file is empty (0 bytes)";
    return Handle();
  }
  if (::access(path.c_str(), R_OK) != 0)
  {
    error = std::string("cannot open for reading: ") + std::strerror(errno);
    return Handle();
  }
  if (H5Fis_hdf5(path.c_str()) <= 0)
  {
    H5Eclear2(H5E_DEFAULT);
    error = "is not an HDF5 file (no HDF5 signature at byte 0, 512, 1024, ...)";
    return Handle();
  }
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_fclose_degree(fapl.Get(), H5F_CLOSE_STRONG);
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.Get()));
  if (!file.Valid())
  {
    error = WithCause("HDF5 file is truncated or damaged: it cannot be opened");
    return Handle();
  }
  Handle root(H5Gopen2(file.Get(), "/", H5P_DEFAULT));
  if (!root.Valid() || H5Aexists(root.Get(), FormatVersionAttribute) <= 0)
  {
    H5Eclear2(H5E_DEFAULT);
    error = std::string("is an HDF5 file but not a MocapVTK take file (its root group has no ") +
      FormatVersionAttribute + " attribute)";
    return Handle();
  }
  std::string attributeError;
  if (!ReadStringAttribute(root.Get(), FormatVersionAttribute, version, attributeError))
  {
    error = "cannot read the format version: " + attributeError;
    return Handle();
  }
  int major = 0;
  int minor = 0;
  if (!ParseVersion(version, major, minor) || major < 1)
  {
    error = "has a malformed format version " + Quote(version) + " (expected major.minor)";
    return Handle();
  }
  if (major > FormatMajor)
  {
    error = "has format version " + version + ", newer than this reader, which reads " +
      std::to_string(FormatMajor) + ".x: update MocapVTK to read it";
    return Handle();
  }
  // Only hard links: the writer makes no other kind, and following a soft or external link
  // could read another file's data into the take, or block on a named pipe (issue 8).
  LinkCheck links;
  if (H5Lvisit(root.Get(), H5_INDEX_NAME, H5_ITER_NATIVE, &LinkCheck::Visit, &links) < 0 ||
      !links.Problem.empty())
  {
    H5Eclear2(H5E_DEFAULT);
    error = links.Problem.empty() ? WithCause("cannot list the file's links") : links.Problem;
    return Handle();
  }
  H5O_info_t takesInfo;
  if (H5Lexists(root.Get(), TakesGroup, H5P_DEFAULT) <= 0 ||
      H5Oget_info_by_name(root.Get(), TakesGroup, &takesInfo, H5P_DEFAULT) < 0 ||
      takesInfo.type != H5O_TYPE_GROUP)
  {
    H5Eclear2(H5E_DEFAULT);
    error = std::string("is a MocapVTK file without its /") + TakesGroup + " group";
    return Handle();
  }
  return file;
}

bool ListTakes(Id file, std::vector<std::string>& names, std::string& error)
{
  ErrorScope quiet;
  Handle takes(H5Gopen2(file, TakesGroup, H5P_DEFAULT));
  if (!takes.Valid())
  {
    error = WithCause(std::string("cannot open group /") + TakesGroup);
    return false;
  }
  return ListLinks(takes.Get(), names, error);
}
// Kept for the take database's callers; the switch itself is mocap::AtomicFile's.
void SetSyncOnCommit(bool sync)
{
  mocap::AtomicFile::SetSyncOnCommit(sync);
}

bool GetSyncOnCommit()
{
  return mocap::AtomicFile::GetSyncOnCommit();
}
} // namespace hdf5
} // namespace mocap
