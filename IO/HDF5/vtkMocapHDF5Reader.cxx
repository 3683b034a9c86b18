#include "vtkMocapHDF5Reader.h"

#include "MocapHDF5File.h"
#include "MocapHDF5Kinematics.h"
#include "MocapParallel.h"
#include "MocapSampleArrays.h"
#include "MocapTakeArrays.h"
#include "vtkMocapTake.h"

#include "vtkBitArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <sys/stat.h>
#include <vector>

vtkStandardNewMacro(vtkMocapHDF5Reader);

namespace
{
namespace h5 = mocap::hdf5;

// No array this format writes has more components than this; a file claiming more is damaged.
constexpr std::int64_t MaximumComponents = 1 << 20;

struct LoadedArray
{
  std::int64_t Index = 0;
  vtkSmartPointer<vtkAbstractArray> Array;
  std::string Role;
  // Format 1.1+: the `derived` name of an array allocated here, to be recomputed by that
  // arithmetic (HDF5Schema.md); empty for a stored array.
  std::string Derivation;
};

// A derived array of a group: its name and `derived` name.
struct DerivedArray
{
  std::string Name;
  std::string Derivation;
};

// A numeric array of `components` x `tuples` values. The take's big double and byte arrays
// come from AllocateSamples (huge pages: first touch of hundreds of MB is a large part of a
// read); the rest from VTK.
vtkSmartPointer<vtkDataArray> NewNumericArray(int type, int components, vtkIdType values)
{
  const vtkIdType tuples = values / components;
  const bool whole = tuples * components == values;
  if (whole && type == VTK_DOUBLE)
  {
    vtkNew<vtkDoubleArray> array;
    mocap::AllocateSamples(array, components, tuples);
    return array.Get();
  }
  if (whole && type == VTK_UNSIGNED_CHAR)
  {
    vtkNew<vtkUnsignedCharArray> array;
    mocap::AllocateSamples(array, components, tuples);
    return array.Get();
  }
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  if (array)
  {
    array->SetNumberOfComponents(components);
    array->SetNumberOfValues(values);
  }
  return array;
}

// Format 1.1's decimal encoding: integers in the file, doubles in memory.
bool ReadDecimal(h5::Id d, const h5::DatasetShape& shape, vtkDataArray* array, int threads,
  std::string& error)
{
  std::vector<std::int64_t> exponents;
  if (!h5::ReadInt64ListAttribute(d, h5::schema::DecimalExponents, exponents,
        static_cast<std::size_t>(shape.Columns), error))
  {
    return false;
  }
  auto* out = static_cast<double*>(array->GetVoidPointer(0));
  // Scratch for the integers, not zero-filled (a zero fill of tens of MB showed in profiles).
  const std::size_t count = static_cast<std::size_t>(shape.Rows * shape.Columns);
  if (shape.TypeSize == 4)
  {
    std::unique_ptr<std::int32_t[]> deltas(new std::int32_t[count]);
    return h5::ReadNumericDataset(d, H5T_NATIVE_INT32, deltas.get(), error, threads) &&
      h5::DecodeDecimal(deltas.get(), shape.Rows, shape.Columns, exponents, out, threads, error);
  }
  std::unique_ptr<std::int64_t[]> deltas(new std::int64_t[count]);
  return h5::ReadNumericDataset(d, H5T_NATIVE_INT64, deltas.get(), error, threads) &&
    h5::DecodeDecimal(deltas.get(), shape.Rows, shape.Columns, exponents, out, threads, error);
}

// Which frames of a per-frame array are kept (FrameStride): frames 0, Stride, 2 Stride, ...
// of Frames frames, each RowsPerFrame rows of the dataset (the joints for point data, 1 for a
// per-frame field-data array). Stride 1 or RowsPerFrame 0: the whole array.
struct Striding
{
  std::int64_t Stride = 1;
  std::int64_t Frames = 0;
  std::int64_t RowsPerFrame = 0; // -1: a field-data array, per frame or not (PerFrame)
  std::int64_t Joints = 0;
  bool Active() const { return this->Stride > 1 && this->RowsPerFrame > 0; }
  std::int64_t KeptFrames() const { return (this->Frames + this->Stride - 1) / this->Stride; }
  std::int64_t KeptRows() const { return this->KeptFrames() * this->RowsPerFrame; }
};

// Rows per block for a strided read: `chunks` of the dataset's chunks (each chunk is inflated
// once; several let the chunks of a block be inflated on several threads), at most the
// dataset's rows and about 64 MB of 8-byte values (a damaged file's chunk size is not
// trusted), a whole number of frames.
std::uint64_t BlockRows(h5::Id d, const h5::DatasetShape& shape, std::int64_t rowsPerFrame,
                        std::uint64_t chunks = 1)
{
  std::uint64_t rows = 1 << 16;
  h5::Handle dcpl(H5Dget_create_plist(d));
  hsize_t chunk[2] = { 0, 0 };
  if (dcpl.Valid() && H5Pget_layout(dcpl.Get()) == H5D_CHUNKED &&
      H5Pget_chunk(dcpl.Get(), 2, chunk) >= 1 && chunk[0] > 0)
  {
    rows = chunk[0];
  }
  const std::uint64_t limit =
    (std::uint64_t(64) << 20) / 8 / std::max<std::uint64_t>(1, shape.Columns);
  rows = std::min({ rows * std::max<std::uint64_t>(1, chunks),
                    std::max<std::uint64_t>(1, shape.Rows), std::max<std::uint64_t>(1, limit) });
  const auto frame = static_cast<std::uint64_t>(std::max<std::int64_t>(1, rowsPerFrame));
  return std::max<std::uint64_t>(1, (rows + frame - 1) / frame) * frame;
}

// Chunks per block of a strided read on `threads` threads: many per thread when every chunk
// holds a kept frame (all are inflated anyway; each block's read allocates its buffers
// afresh), else one (blocks without one are skipped).
std::uint64_t ChunksPerBlock(h5::Id d, const Striding& s, int threads)
{
  h5::Handle dcpl(H5Dget_create_plist(d));
  hsize_t chunk[2] = { 0, 0 };
  if (!dcpl.Valid() || H5Pget_layout(dcpl.Get()) != H5D_CHUNKED ||
      H5Pget_chunk(dcpl.Get(), 2, chunk) < 1 || chunk[0] == 0 ||
      static_cast<std::uint64_t>(s.Stride * s.RowsPerFrame) > chunk[0])
  {
    return 1;
  }
  return 32 * static_cast<std::uint64_t>(threads > 0 ? threads : mocap::DefaultThreads());
}

// The kept frames' rows of a numeric dataset (rows x columns) into `out`, as `nativeType`: a
// block of whole chunks at a time (a block without a kept frame is not read; the chunks of a
// block inflated on `threads` threads), the kept rows copied out. (One strided hyperslab
// selection was slower: HDF5 builds a span per frame.)
bool ReadNumericStrided(h5::Id d, h5::Id nativeType, const h5::DatasetShape& shape,
                        const Striding& s, void* out, int threads, std::string& error)
{
  const std::uint64_t columns = shape.Columns;
  const std::uint64_t rowsPerFrame = static_cast<std::uint64_t>(s.RowsPerFrame);
  const std::uint64_t stride = static_cast<std::uint64_t>(s.Stride);
  const std::uint64_t blockRows =
    BlockRows(d, shape, s.RowsPerFrame, ChunksPerBlock(d, s, threads));
  const std::size_t rowBytes = H5Tget_size(nativeType) * columns;
  std::vector<unsigned char> block(static_cast<std::size_t>(blockRows) * rowBytes);
  auto* to = static_cast<unsigned char*>(out);
  for (std::uint64_t row0 = 0; row0 < shape.Rows; row0 += blockRows)
  {
    const std::uint64_t rows = std::min(blockRows, shape.Rows - row0);
    const std::uint64_t first = (row0 / rowsPerFrame + stride - 1) / stride * stride;
    if (first * rowsPerFrame >= row0 + rows)
    {
      continue; // no kept frame in this block
    }
    if (!h5::ReadNumericRows(d, nativeType, row0, rows, block.data(), error, threads))
    {
      return false;
    }
    for (std::uint64_t f = first; f * rowsPerFrame < row0 + rows; f += stride)
    {
      std::copy_n(block.data() + (f * rowsPerFrame - row0) * rowBytes, rowsPerFrame * rowBytes,
                  to + (f / stride) * rowsPerFrame * rowBytes);
    }
  }
  return true;
}

// Format 1.1's decimal encoding, kept frames only: the deltas run down all rows, so every row
// is read, a block of whole chunks at a time (inflated on `threads` threads), as the file's
// integers; the running sums are carried through every row and only the kept rows' values
// are decoded (from their differences, with DecodeDecimal).
template <typename T>
bool ReadDecimalStridedT(h5::Id d, h5::Id nativeType, const h5::DatasetShape& shape,
                         const Striding& s, const std::vector<std::int64_t>& exponents, double* out,
                         int threads, std::string& error)
{
  const std::uint64_t columns = shape.Columns;
  const std::uint64_t rowsPerFrame = static_cast<std::uint64_t>(s.RowsPerFrame);
  const std::uint64_t stride = static_cast<std::uint64_t>(s.Stride);
  const std::uint64_t blockRows =
    BlockRows(d, shape, s.RowsPerFrame, ChunksPerBlock(d, s, threads));
  std::vector<T> block(static_cast<std::size_t>(blockRows * columns));
  // Unsigned sums: no overflow on damaged data (DecodeDecimal then rejects the value).
  std::vector<std::uint64_t> running(static_cast<std::size_t>(columns), 0);
  std::vector<std::uint64_t> previous(running);
  // Not zero-filled: every kept row is written below.
  std::unique_ptr<std::int64_t[]> kept(
    new std::int64_t[static_cast<std::size_t>(s.KeptRows() * columns)]);
  for (std::uint64_t row0 = 0; row0 < shape.Rows; row0 += blockRows)
  {
    const std::uint64_t rows = std::min(blockRows, shape.Rows - row0);
    if (!h5::ReadNumericRows(d, nativeType, row0, rows, block.data(), error, threads))
    {
      return false;
    }
    for (std::uint64_t r = 0; r < rows; ++r)
    {
      const T* from = block.data() + r * columns;
      for (std::uint64_t c = 0; c < columns; ++c)
      {
        running[c] += static_cast<std::uint64_t>(static_cast<std::int64_t>(from[c]));
      }
      const std::uint64_t row = row0 + r, frame = row / rowsPerFrame;
      if (frame % stride == 0)
      {
        std::int64_t* to =
          kept.get() + ((frame / stride) * rowsPerFrame + row % rowsPerFrame) * columns;
        for (std::uint64_t c = 0; c < columns; ++c)
        {
          to[c] = static_cast<std::int64_t>(running[c] - previous[c]);
          previous[c] = running[c];
        }
      }
    }
  }
  return h5::DecodeDecimal(kept.get(), static_cast<std::uint64_t>(s.KeptRows()), columns,
                           exponents, out, threads, error);
}

bool ReadDecimalStrided(h5::Id d, const h5::DatasetShape& shape, const Striding& s,
                        vtkDataArray* array, int threads, std::string& error)
{
  std::vector<std::int64_t> exponents;
  if (!h5::ReadInt64ListAttribute(d, h5::schema::DecimalExponents, exponents,
                                  static_cast<std::size_t>(shape.Columns), error))
  {
    return false;
  }
  auto* out = static_cast<double*>(array->GetVoidPointer(0));
  return shape.TypeSize == 4 ? ReadDecimalStridedT<std::int32_t>(d, H5T_NATIVE_INT32, shape, s,
                                                                 exponents, out, threads, error)
                             : ReadDecimalStridedT<std::int64_t>(d, H5T_NATIVE_INT64, shape, s,
                                                                 exponents, out, threads, error);
}

// The kept frames of any array read whole (strings, bits, a one-column layout).
vtkSmartPointer<vtkAbstractArray> KeepFrames(vtkAbstractArray* source, const Striding& s)
{
  auto kept = vtkSmartPointer<vtkAbstractArray>::Take(source->NewInstance());
  kept->SetNumberOfComponents(source->GetNumberOfComponents());
  kept->SetNumberOfTuples(static_cast<vtkIdType>(s.KeptRows()));
  vtkIdType to = 0;
  for (std::int64_t f = 0; f < s.Frames; f += s.Stride)
  {
    for (std::int64_t r = 0; r < s.RowsPerFrame; ++r)
    {
      kept->SetTuple(to++, static_cast<vtkIdType>(f * s.RowsPerFrame + r), source);
    }
  }
  return kept;
}

// Whether field-data array `link` of `tuples` tuples has one tuple per frame (FrameStride).
bool PerFrame(const std::string& link, std::int64_t tuples, const Striding& s)
{
  return tuples == s.Frames &&
    (s.Frames != s.Joints || link == "BVH:Motion" || link == mocap::arrays::FrameTimes ||
      link == mocap::arrays::FrameNumbers);
}

bool ReadArray(h5::Id group, const std::string& link, vtkIdType expectedTuples,
  const char* expectedWhat, LoadedArray& out, int threads, std::string& error,
  Striding strided = Striding())
{
  auto fail = [&](const std::string& message)
  {
    error = "dataset '" + link + "': " + message;
    return false;
  };
  h5::DatasetShape shape;
  h5::Handle dataset = h5::OpenDataset(group, link, shape, error);
  if (!dataset.Valid())
  {
    return false;
  }
  const h5::Id d = dataset.Get();
  std::int64_t type = 0;
  std::int64_t components = 0;
  std::int64_t tuples = 0;
  std::int64_t values = 0;
  std::string why;
  if (!h5::ReadInt64Attribute(d, h5::schema::Index, out.Index, why) ||
      !h5::ReadInt64Attribute(d, h5::schema::VTKDataType, type, why) ||
      !h5::ReadInt64Attribute(d, h5::schema::Components, components, why) ||
      !h5::ReadInt64Attribute(d, h5::schema::Tuples, tuples, why) ||
      !h5::ReadInt64Attribute(d, h5::schema::Values, values, why))
  {
    return fail(why);
  }
  if (components < 1 || components > MaximumComponents || tuples < 0 || values < 0)
  {
    return fail("implausible components " + std::to_string(components) + ", tuples " +
                std::to_string(tuples) + " or values " + std::to_string(values));
  }
  if (strided.RowsPerFrame < 0)
  {
    strided.RowsPerFrame = PerFrame(link, tuples, strided) ? 1 : 0;
  }
  if (strided.Active() && tuples != strided.Frames * strided.RowsPerFrame)
  {
    return fail("has " + std::to_string(tuples) + " tuples, not " +
      std::to_string(strided.RowsPerFrame) + " per frame of " + std::to_string(strided.Frames));
  }
  // The values this array holds in memory: the kept frames' only when strided.
  const vtkIdType kept = strided.Active() ? strided.KeptRows() * components : values;
  // Format 1.1: what this reader does not know is refused by name, never misread.
  std::string derived;
  std::string encoding;
  if ((h5::HasAttribute(d, h5::schema::Derived) &&
        !h5::ReadStringAttribute(d, h5::schema::Derived, derived, why)) ||
    (h5::HasAttribute(d, h5::schema::Encoding) &&
      !h5::ReadStringAttribute(d, h5::schema::Encoding, encoding, why)))
  {
    return fail(why);
  }
  if (!derived.empty())
  {
    if (derived != h5::schema::BVHForwardKinematics &&
      derived != h5::schema::BVHForwardKinematicsPortable)
    {
      return fail("is derived by '" + derived +
        "', which this reader does not know (the file is of a newer format: update MocapVTK)");
    }
    // A placeholder: no rows stored; the array is allocated here and recomputed by the reader.
    if (type != VTK_DOUBLE || shape.TypeClass != h5::DatasetShape::Float || shape.Rows != 0 ||
      shape.Columns != static_cast<std::uint64_t>(components) ||
      tuples * components != values || (expectedTuples >= 0 && tuples != expectedTuples))
    {
      return fail("is a derived placeholder that is not an empty dataset of doubles with " +
        std::to_string(components) + " columns for " + std::to_string(expectedTuples) +
        " tuples");
    }
    try
    {
      out.Array = NewNumericArray(VTK_DOUBLE, static_cast<int>(components), kept);
    }
    catch (const std::bad_alloc&)
    {
      return fail("not enough memory for " + std::to_string(values) + " values");
    }
    out.Derivation = derived;
  }
  else if (!encoding.empty() && !(type == VTK_STRING && encoding == "bytes"))
  {
    if (encoding != h5::schema::DecimalEncoding)
    {
      return fail("has encoding '" + encoding +
        "', which this reader does not know (the file is of a newer format: update MocapVTK)");
    }
    if (type != VTK_DOUBLE || shape.TypeClass != h5::DatasetShape::Integer || !shape.Signed ||
      (shape.TypeSize != 4 && shape.TypeSize != 8) ||
      shape.Columns != static_cast<std::uint64_t>(components) ||
      shape.Rows != static_cast<std::uint64_t>(tuples) || tuples * components != values ||
      (expectedTuples >= 0 && tuples != expectedTuples))
    {
      return fail("is decimal-encoded but is not " + std::to_string(tuples) + " x " +
        std::to_string(components) + " 32- or 64-bit integers for a double array");
    }
    vtkSmartPointer<vtkDataArray> array;
    try
    {
      array = NewNumericArray(VTK_DOUBLE, static_cast<int>(components), kept);
    }
    catch (const std::bad_alloc&)
    {
      return fail("not enough memory for " + std::to_string(values) + " values");
    }
    if (values > 0 &&
      !(strided.Active() ? ReadDecimalStrided(d, shape, strided, array, threads, why)
                         : ReadDecimal(d, shape, array, threads, why)))
    {
      return fail(why);
    }
    out.Array = array;
  }
  // The dataset's own shape (already checked against its stored bytes) must be what the
  // attributes claim: tuples x components, or one column of values.
  const std::uint64_t rows = shape.Rows;
  const std::uint64_t columns = shape.Columns;
  const bool whole = columns == static_cast<std::uint64_t>(components) &&
    rows == static_cast<std::uint64_t>(tuples) &&
    rows * columns == static_cast<std::uint64_t>(values);
  const bool flat = columns == 1 && rows == static_cast<std::uint64_t>(values) &&
    static_cast<std::uint64_t>(tuples) == (rows + components - 1) / components;
  if (out.Array)
  {
    // derived or decoded above
  }
  else if (!whole && !flat)
  {
    return fail("its shape " + std::to_string(rows) + " x " + std::to_string(columns) +
                " disagrees with its attributes (" + std::to_string(tuples) + " tuples of " +
                std::to_string(components) + " components, " + std::to_string(values) + " values)");
  }
  if (expectedTuples >= 0 && tuples != expectedTuples)
  {
    return fail("has " + std::to_string(tuples) + " tuples but " + expectedWhat + " " +
                std::to_string(expectedTuples));
  }

  if (out.Array)
  {
  }
  else if (type == VTK_STRING)
  {
    if (shape.TypeClass != h5::DatasetShape::String && shape.TypeClass != h5::DatasetShape::Bytes)
    {
      return fail("is declared a string array but does not hold strings");
    }
    std::vector<std::string> texts;
    if (!h5::ReadStringDataset(d, shape, texts, why))
    {
      return fail(why);
    }
    vtkNew<vtkStringArray> strings;
    strings->SetNumberOfComponents(static_cast<int>(components));
    strings->SetNumberOfValues(values);
    for (vtkIdType i = 0; i < values; ++i)
    {
      strings->SetValue(i, std::move(texts[i]));
    }
    out.Array = strings;
  }
  else
  {
    const h5::Id nativeType = h5::NativeTypeForVTK(static_cast<int>(type));
    if (nativeType < 0)
    {
      return fail("has unsupported vtk_data_type " + std::to_string(type));
    }
    const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
    const auto expectedClass = floating ? h5::DatasetShape::Float : h5::DatasetShape::Integer;
    if (shape.TypeClass != expectedClass)
    {
      return fail(std::string("is declared ") + (floating ? "floating-point" : "integer") +
                  " (vtk_data_type " + std::to_string(type) +
                  ") but stores another kind of number");
    }
    if (type == VTK_BIT)
    {
      std::vector<unsigned char> bytes(static_cast<std::size_t>(values));
      if (!h5::ReadNumericDataset(d, nativeType, bytes.data(), why, threads))
      {
        return fail(why);
      }
      vtkNew<vtkBitArray> bits;
      bits->SetNumberOfComponents(static_cast<int>(components));
      bits->SetNumberOfValues(values);
      for (vtkIdType i = 0; i < values; ++i)
      {
        bits->SetValue(i, bytes[i] != 0);
      }
      out.Array = bits;
    }
    else
    {
      // Strided: only the kept rows are read (the array's own two-dimensional layout).
      const bool rows = strided.Active() && whole;
      vtkSmartPointer<vtkDataArray> array;
      try
      {
        array = NewNumericArray(
          static_cast<int>(type), static_cast<int>(components), rows ? kept : values);
      }
      catch (const std::bad_alloc&)
      {
        return fail("not enough memory for " + std::to_string(values) + " values");
      }
      if (!array)
      {
        return fail("has unsupported vtk_data_type " + std::to_string(type));
      }
      if (values > 0 &&
        !(rows ? ReadNumericStrided(
                   d, nativeType, shape, strided, array->GetVoidPointer(0), threads, why)
               : h5::ReadNumericDataset(d, nativeType, array->GetVoidPointer(0), why, threads)))
      {
        return fail(why);
      }
      out.Array = array;
    }
  }

  if (strided.Active() && out.Array->GetNumberOfValues() != kept)
  {
    out.Array = KeepFrames(out.Array, strided); // read whole (strings, bits, one column)
  }
  if (h5::HasAttribute(d, h5::schema::Name))
  {
    std::string name;
    if (!h5::ReadStringAttribute(d, h5::schema::Name, name, why))
    {
      return fail(why);
    }
    out.Array->SetName(name.c_str());
  }
  if (h5::HasAttribute(d, h5::schema::ComponentNames))
  {
    std::vector<std::string> names;
    if (!h5::ReadStringListAttribute(d, h5::schema::ComponentNames, names, why))
    {
      return fail(why);
    }
    for (std::size_t c = 0; c < names.size() && c < static_cast<std::size_t>(components); ++c)
    {
      if (!names[c].empty())
      {
        out.Array->SetComponentName(static_cast<vtkIdType>(c), names[c].c_str());
      }
    }
  }
  if (h5::HasAttribute(d, h5::schema::Attribute) &&
      !h5::ReadStringAttribute(d, h5::schema::Attribute, out.Role, why))
  {
    return fail(why);
  }
  return true;
}

int AttributeTypeFromName(const std::string& name)
{
  for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
  {
    if (name == vtkDataSetAttributes::GetAttributeTypeAsString(t))
    {
      return t;
    }
  }
  return -1;
}

// Reads every array of `groupName` in `parent` into `fd` in their written order; the names
// of derived (format 1.1) arrays, still to be computed, go to `derived`.
bool ReadArrayGroup(h5::Id parent, const char* groupName, vtkIdType expectedTuples,
                    const char* expectedWhat, vtkFieldData* fd, int threads, std::string& error,
                    std::vector<DerivedArray>* derived = nullptr,
                    const Striding& strided = Striding())
{
  h5::ErrorScope quiet;
  H5O_info_t info;
  if (H5Lexists(parent, groupName, H5P_DEFAULT) <= 0 ||
      H5Oget_info_by_name(parent, groupName, &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_GROUP)
  {
    H5Eclear2(H5E_DEFAULT);
    error = std::string("group '") + groupName + "' is missing";
    return false;
  }
  h5::Handle group(H5Gopen2(parent, groupName, H5P_DEFAULT));
  std::vector<std::string> links;
  if (!group.Valid() || !h5::ListLinks(group.Get(), links, error))
  {
    error = std::string("group '") + groupName + "': " + error;
    return false;
  }
  std::vector<LoadedArray> arrays(links.size());
  std::set<std::int64_t> indices;
  for (std::size_t i = 0; i < links.size(); ++i)
  {
    if (!ReadArray(
          group.Get(), links[i], expectedTuples, expectedWhat, arrays[i], threads, error, strided))
    {
      error = std::string("group '") + groupName + "', " + error;
      return false;
    }
    if (!indices.insert(arrays[i].Index).second)
    {
      error = std::string("group '") + groupName + "' has two arrays with index " +
        std::to_string(arrays[i].Index);
      return false;
    }
  }
  std::sort(arrays.begin(), arrays.end(),
            [](const LoadedArray& a, const LoadedArray& b) { return a.Index < b.Index; });
  auto* attributes = vtkDataSetAttributes::SafeDownCast(fd);
  for (const auto& loaded : arrays)
  {
    if (!loaded.Derivation.empty())
    {
      if (!derived)
      {
        error = std::string("group '") + groupName + "' holds a derived array, which only " +
          "points and point data may be";
        return false;
      }
      derived->push_back(
        { loaded.Array->GetName() ? loaded.Array->GetName() : "", loaded.Derivation });
    }
    const int position = fd->AddArray(loaded.Array);
    const int role = AttributeTypeFromName(loaded.Role);
    if (attributes && role >= 0)
    {
      attributes->SetActiveAttribute(position, role);
    }
  }
  return true;
}

unsigned long ErrorCodeFor(const std::string& path)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    return vtkErrorCode::FileNotFoundError;
  }
  return S_ISREG(info.st_mode) ? vtkErrorCode::FileFormatError : vtkErrorCode::CannotOpenFileError;
}

// The frame and joint counts of a take group, checked against each other.
bool ReadCounts(h5::Id group, std::int64_t& frames, std::int64_t& joints, std::string& error)
{
  std::string kind;
  if (!h5::ReadStringAttribute(group, h5::schema::Kind, kind, error) || kind != "take")
  {
    error = "is not a take group (attribute mocapvtk_kind: " + (kind.empty() ? error : kind) + ")";
    return false;
  }
  std::int64_t points = 0;
  if (!h5::ReadInt64Attribute(group, h5::schema::Frames, frames, error) ||
      !h5::ReadInt64Attribute(group, h5::schema::Joints, joints, error) ||
      !h5::ReadInt64Attribute(group, h5::schema::Points, points, error))
  {
    return false;
  }
  if (frames < 0 || joints < 0 || joints > std::numeric_limits<int>::max() ||
      (joints > 0 && frames > std::numeric_limits<std::int64_t>::max() / 4 / joints) ||
      points != frames * joints)
  {
    error = "declares " + std::to_string(frames) + " frames of " + std::to_string(joints) +
      " joints and " + std::to_string(points) + " points, which do not agree";
    return false;
  }
  return true;
}

// The group of take `name` in `file`, checked to be a take, with its frame and joint counts.
h5::Handle OpenTakeGroup(h5::Id file, const std::string& name, std::int64_t& frames,
  std::int64_t& joints, std::string& error)
{
  h5::ErrorScope quiet;
  const std::string where = "take '" + name + "' ";
  const std::string path = std::string(h5::TakesGroup) + "/" + name;
  H5O_info_t info;
  if (H5Oget_info_by_name(file, path.c_str(), &info, H5P_DEFAULT) < 0 ||
    info.type != H5O_TYPE_GROUP)
  {
    H5Eclear2(H5E_DEFAULT);
    error = where + "is not a group";
    return h5::Handle();
  }
  h5::Handle group(H5Gopen2(file, path.c_str(), H5P_DEFAULT));
  if (!group.Valid() || !ReadCounts(group.Get(), frames, joints, error))
  {
    error = where + error;
    return h5::Handle();
  }
  return group;
}

// A double attribute of a take group ("frame_rate", "start_time"), `fallback` when absent.
double DoubleAttribute(h5::Id group, const char* name, double fallback)
{
  double value = fallback;
  std::string error;
  return h5::HasAttribute(group, name) && h5::ReadDoubleAttribute(group, name, value, error) &&
      std::isfinite(value)
    ? value
    : fallback;
}
} // namespace

vtkMocapHDF5Reader::vtkMocapHDF5Reader()
{
  this->SetNumberOfOutputPorts(2);
  this->TakeNames = vtkSmartPointer<vtkStringArray>::New();
  this->TakeNames->SetName("TakeNames");
}

vtkMocapHDF5Reader::~vtkMocapHDF5Reader()
{
  this->SetTakeName(nullptr);
}

void vtkMocapHDF5Reader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TakeName: " << (this->TakeName ? this->TakeName : "") << "\n";
  os << indent << "FrameStride: " << this->FrameStride << "\n";
  os << indent << "CurrentTakeName: " << this->CurrentTakeName << "\n";
  os << indent << "Takes in file: " << this->TakeNames->GetNumberOfValues() << "\n";
}

int vtkMocapHDF5Reader::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

vtkStringArray* vtkMocapHDF5Reader::GetTakeNames()
{
  return this->TakeNames;
}

vtkTable* vtkMocapHDF5Reader::GetAnalogOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

bool vtkMocapHDF5Reader::ListTakes(const char* fileName, vtkStringArray* names)
{
  if (names)
  {
    names->Initialize();
  }
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(fileName);
  reader->UpdateInformation();
  if (reader->GetErrorCode() != vtkErrorCode::NoError || !reader->GetLastError().empty())
  {
    return false;
  }
  if (names)
  {
    names->DeepCopy(reader->GetTakeNames());
  }
  return true;
}

bool vtkMocapHDF5Reader::ReadInformation(const std::string& fileName, TakeInformation& information)
{
  this->TakeNames->Initialize();
  this->CurrentTakeName.clear();
  std::string version;
  std::string error;
  h5::Handle file = h5::OpenTakeFile(fileName.c_str(), version, error);
  std::vector<std::string> names;
  if (!file.Valid() || !h5::ListTakes(file.Get(), names, error))
  {
    return this->Fail(ErrorCodeFor(fileName), error);
  }
  for (const auto& name : names)
  {
    this->TakeNames->InsertNextValue(name);
  }
  const std::string wanted = this->TakeName ? this->TakeName : "";
  if (wanted.empty())
  {
    // A file with no takes can still be listed; reading it fails in RequestData.
    this->CurrentTakeName = names.empty() ? "" : names.front();
  }
  else if (std::find(names.begin(), names.end(), wanted) != names.end())
  {
    this->CurrentTakeName = wanted;
  }
  else
  {
    std::string list;
    for (const auto& name : names)
    {
      list += (list.empty() ? "" : ", ") + name;
    }
    return this->Fail(vtkErrorCode::FileFormatError,
      "it has no take named '" + wanted + "' (it holds: " + (list.empty() ? "none" : list) + ")");
  }
  if (this->CurrentTakeName.empty())
  {
    return true; // nothing to describe
  }
  // The take's shape from its group's attributes: no dataset is read.
  std::int64_t frames = 0;
  std::int64_t joints = 0;
  h5::Handle group = OpenTakeGroup(file.Get(), this->CurrentTakeName, frames, joints, error);
  if (!group.Valid())
  {
    return this->Fail(vtkErrorCode::FileFormatError, error);
  }
  const std::int64_t stride = this->FrameStride;
  information.Frames = static_cast<vtkIdType>((frames + stride - 1) / stride);
  information.Joints = static_cast<int>(joints);
  information.FrameRate = DoubleAttribute(group.Get(), h5::schema::FrameRate, 0.0) / stride;
  information.StartTime = DoubleAttribute(group.Get(), h5::schema::StartTime, 0.0);
  return true;
}

bool vtkMocapHDF5Reader::ReadTake(
  const std::string& fileName, vtkPolyData* take, vtkTable* analog, std::string& error)
{
  if (this->CurrentTakeName.empty())
  {
    error = "the file holds no takes";
    return false;
  }
  const std::string where = "take '" + this->CurrentTakeName + "' ";
  std::string version;
  h5::Handle file = h5::OpenTakeFile(fileName.c_str(), version, error);
  if (!file.Valid())
  {
    return false;
  }
  h5::ErrorScope quiet;
  std::int64_t frames = 0;
  std::int64_t joints = 0;
  h5::Handle group = OpenTakeGroup(file.Get(), this->CurrentTakeName, frames, joints, error);
  if (!group.Valid())
  {
    return false;
  }
  const vtkIdType points = frames * joints;
  const int threads = this->GetEffectiveThreads();
  // FrameStride: the kept frames of the points and point data (joints rows per frame) and of
  // the per-frame field-data arrays.
  Striding perPoint;
  perPoint.Stride = this->FrameStride;
  perPoint.Frames = frames;
  perPoint.Joints = joints;
  perPoint.RowsPerFrame = joints;
  Striding perField = perPoint;
  perField.RowsPerFrame = -1;
  const std::int64_t keptFrames = perPoint.KeptFrames();

  LoadedArray coordinates;
  if (!ReadArray(group.Get(), h5::schema::Points, points,
                 "the take declares frames x joints =", coordinates, threads, error, perPoint))
  {
    error = where + error;
    return false;
  }
  auto* coordinateArray = vtkDataArray::SafeDownCast(coordinates.Array);
  if (!coordinateArray || coordinateArray->GetNumberOfComponents() != 3)
  {
    error = where + "dataset 'points' is not a numeric array of 3 components";
    return false;
  }
  vtkNew<vtkPoints> pointSet;
  pointSet->SetData(coordinateArray);
  take->SetPoints(pointSet);
  this->UpdateProgress(0.4);

  std::vector<DerivedArray> derived;
  if (!ReadArrayGroup(group.Get(), h5::schema::PointData, points,
                      "the take declares frames x joints =", take->GetPointData(), threads,
                      error, &derived, perPoint))
  {
    error = where + error;
    return false;
  }
  this->UpdateProgress(0.7);
  if (!ReadArrayGroup(group.Get(), h5::schema::FieldData, -1, "", take->GetFieldData(), threads,
        error, nullptr, perField))
  {
    error = where + error;
    return false;
  }
  if (this->FrameStride > 1)
  {
    // In place, so the arrays keep their written order.
    const double k = this->FrameStride;
    for (const auto& scaled : { std::make_pair(mocap::arrays::FrameRate, 1.0 / k),
           std::make_pair("BVH:FrameTime", k) })
    {
      auto* array = vtkDataArray::SafeDownCast(
        take->GetFieldData()->GetAbstractArray(scaled.first));
      if (array && array->GetNumberOfTuples() == 1 && array->GetNumberOfComponents() == 1)
      {
        array->SetTuple1(0, array->GetTuple1(0) * scaled.second);
      }
    }
  }
  this->UpdateProgress(0.8);
  // Format 1.1: points and Orientation recomputed from the BVH channels, both or neither.
  if (!coordinates.Derivation.empty() || !derived.empty())
  {
    double scale = 0.0;
    h5::Handle pointsDataset(H5Dopen2(group.Get(), h5::schema::Points, H5P_DEFAULT));
    if (coordinates.Derivation.empty() || derived.size() != 1 ||
      derived[0].Name != mocap::arrays::Orientation ||
      derived[0].Derivation != coordinates.Derivation || !pointsDataset.Valid() ||
      !h5::ReadDoubleAttribute(pointsDataset.Get(), h5::schema::LengthScale, scale, error) ||
      !mocap::hdf5::ComputeBVHForwardKinematics(take, scale,
        coordinates.Derivation == h5::schema::BVHForwardKinematics ? mocap::bvh::SinCos::Libm
                                                                   : mocap::bvh::SinCos::Portable,
        threads, error))
    {
      error = where + "cannot recompute its points and orientations from the BVH channels: " +
        (error.empty() ? "only points and Orientation, together and by the same arithmetic, "
                         "can be derived"
                       : error);
      return false;
    }
  }
  const std::string invalid = vtkMocapTake::Validate(take);
  if (!invalid.empty())
  {
    error = where + "is not a sound take: " + invalid;
    return false;
  }
  if (vtkMocapTake::GetNumberOfFrames(take) != keptFrames)
  {
    error = where + "declares " + std::to_string(frames) + " frames but its arrays hold " +
      std::to_string(vtkMocapTake::GetNumberOfFrames(take));
    return false;
  }

  if (this->FrameStride == 1 && H5Lexists(group.Get(), h5::schema::Analog, H5P_DEFAULT) > 0)
  {
    h5::Handle analogGroup(H5Gopen2(group.Get(), h5::schema::Analog, H5P_DEFAULT));
    std::int64_t rows = 0;
    if (!analogGroup.Valid() ||
        !h5::ReadInt64Attribute(analogGroup.Get(), h5::schema::Rows, rows, error) || rows < 0)
    {
      error = where + "group 'analog': " + (error.empty() ? "bad rows attribute" : error);
      return false;
    }
    if (!ReadArrayGroup(group.Get(), h5::schema::Analog, rows,
                        "the analog table declares rows =", analog->GetRowData(), threads,
                        error))
    {
      error = where + error;
      return false;
    }
  }
  H5Eclear2(H5E_DEFAULT);
  return true;
}

bool vtkMocapHDF5Reader::ReadData(
  const std::string& fileName, vtkPolyData* take, const std::vector<vtkDataObject*>& outputs)
{
  vtkTable* analog = outputs.size() > 1 ? vtkTable::SafeDownCast(outputs[1]) : nullptr;
  if (!analog)
  {
    return this->Fail(vtkErrorCode::UnknownError, "output port 1 is not a vtkTable");
  }
  std::string error;
  if (!this->ReadTake(fileName, take, analog, error))
  {
    take->Initialize();
    analog->Initialize();
    return this->Fail(ErrorCodeFor(fileName), error);
  }
  return true;
}

std::string vtkMocapHDF5Reader::GetSettingsKey()
{
  return this->Superclass::GetSettingsKey() +
    "|TakeName=" + std::string(this->TakeName ? this->TakeName : "") +
    "|FrameStride=" + std::to_string(this->FrameStride);
}
