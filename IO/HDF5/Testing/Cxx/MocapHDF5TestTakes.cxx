#include "MocapHDF5TestTakes.h"

#include "MocapTakeArrays.h"
#include "vtkMocapTake.h"

#include "vtkBitArray.h"
#include "vtkCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkLongLongArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShortArray.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace mocap
{
namespace testing
{
double PayloadNaN()
{
  const std::uint64_t bits = 0x7ff8000000000abcULL;
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

vtkSmartPointer<vtkPolyData> MakeTake(
  vtkIdType frames, int joints, bool markerOnly, bool extras, int seed)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, frames, joints, !markerOnly);
  for (int j = 0; j < joints; ++j)
  {
    vtkMocapTake::SetJoint(take, j, "joint_" + std::to_string(j) + (j == 1 ? "_Höfte" : ""),
      j - 1);
  }
  vtkMocapTake::SetFrameRate(take, 120.0);
  vtkMocapTake::SetStartTime(take, 0.25);
  vtkMocapTake::SetUnits(take, "mm");
  vtkMocapTake::SetUpAxis(take, "Z");
  vtkMocapTake::SetSource(take, "BVH", "/some/where/take_" + std::to_string(seed) + ".bvh");

  const vtkIdType n = frames * joints;
  auto* valid = vtkUnsignedCharArray::SafeDownCast(
    take->GetPointData()->GetArray(mocap::arrays::Valid));
  auto* orientation =
    vtkDoubleArray::SafeDownCast(take->GetPointData()->GetArray(mocap::arrays::Orientation));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType cycle = (i + seed) % 3;
    valid->SetValue(i, cycle == 0 ? mocap::Measured : cycle == 1 ? mocap::Filled : mocap::Missing);
    if (valid->GetValue(i) == mocap::Missing)
    {
      take->GetPoints()->SetPoint(i, PayloadNaN(), PayloadNaN(), PayloadNaN());
    }
    else
    {
      take->GetPoints()->SetPoint(
        i, (i + seed) / 3.0, -1e-300 * (i + 1), std::sqrt(2.0) * (i + seed) + 1e10);
    }
    if (orientation)
    {
      const double a = 0.01 * (i + seed);
      orientation->SetTuple4(i, std::cos(a), std::sin(a) / std::sqrt(3.0),
        -std::sin(a) / std::sqrt(3.0), std::sin(a) / std::sqrt(3.0));
    }
  }
  // Valid must hold all three states somewhere.
  if (n >= 3)
  {
    valid->SetValue(0, mocap::Measured);
    valid->SetValue(1, mocap::Filled);
    valid->SetValue(2, mocap::Missing);
    take->GetPoints()->SetPoint(2, PayloadNaN(), PayloadNaN(), PayloadNaN());
  }
  if (!extras)
  {
    return take;
  }

  vtkPointData* pd = take->GetPointData();
  vtkNew<vtkFloatArray> residual;
  residual->SetName(mocap::arrays::Residual);
  residual->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    residual->SetValue(i, i % 5 == 0 ? -1.0f : 0.1f * (i + seed));
  }
  pd->AddArray(residual);
  pd->SetActiveScalars(mocap::arrays::Residual);
  vtkNew<vtkIntArray> ids;
  ids->SetName("MarkerId");
  ids->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    ids->SetValue(i, static_cast<int>(i * 7919 - 100000 + seed));
  }
  pd->AddArray(ids);
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("Flags");
  flags->SetNumberOfComponents(2);
  flags->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < 2 * n; ++i)
  {
    flags->SetValue(i, static_cast<unsigned char>((i * 37 + seed) & 0xff));
  }
  pd->AddArray(flags);
  vtkNew<vtkDoubleArray> wrench;
  wrench->SetName("Wrench");
  wrench->SetNumberOfComponents(6);
  const char* names[] = { "Fx", "Fy", "Fz", "Mx", "My", "Mz" };
  for (int c = 0; c < 6; ++c)
  {
    wrench->SetComponentName(c, names[c]);
  }
  wrench->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < 6 * n; ++i)
  {
    wrench->SetValue(i, i % 11 == 3 ? PayloadNaN() : std::exp(0.001 * (i + seed)));
  }
  pd->AddArray(wrench);
  vtkNew<vtkBitArray> bits;
  bits->SetName("Bits");
  bits->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    bits->SetValue(i, (i * 3 + seed) % 4 == 1);
  }
  pd->AddArray(bits);
  vtkNew<vtkIdTypeArray> globalIds;
  globalIds->SetName("SampleIds");
  globalIds->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    globalIds->SetValue(i, (static_cast<vtkIdType>(1) << 40) + i);
  }
  pd->AddArray(globalIds);

  vtkFieldData* fd = take->GetFieldData();
  vtkNew<vtkStringArray> labels;
  labels->SetName("POINT:LABELS");
  labels->InsertNextValue("LASI");
  labels->InsertNextValue("");
  labels->InsertNextValue("Ünïcødé ✓");
  labels->InsertNextValue("with trailing spaces   ");
  fd->AddArray(labels);
  vtkNew<vtkStringArray> raw;
  raw->SetName("ANALOG/DESCRIPTIONS");
  raw->SetNumberOfComponents(2);
  raw->InsertNextValue(std::string("nul\0inside", 10));
  raw->InsertNextValue("plain");
  raw->InsertNextValue("");
  raw->InsertNextValue(std::string(300, 'x'));
  fd->AddArray(raw);
  vtkNew<vtkShortArray> shorts;
  shorts->SetName("POINT:USED");
  shorts->InsertNextValue(-32768);
  shorts->InsertNextValue(static_cast<short>(seed));
  fd->AddArray(shorts);
  vtkNew<vtkUnsignedShortArray> ushorts;
  ushorts->SetName("ushort");
  ushorts->InsertNextValue(65535);
  fd->AddArray(ushorts);
  vtkNew<vtkSignedCharArray> schars;
  schars->SetName("schar");
  schars->InsertNextValue(-128);
  schars->InsertNextValue(127);
  fd->AddArray(schars);
  vtkNew<vtkLongLongArray> longs;
  longs->SetName("longlong");
  longs->InsertNextValue(-9223372036854775807LL - 1);
  fd->AddArray(longs);
  vtkNew<vtkUnsignedIntArray> uints;
  uints->SetName("uint");
  uints->InsertNextValue(4294967295u);
  fd->AddArray(uints);
  vtkNew<vtkCharArray> chars;
  chars->SetName("#3");
  chars->InsertNextValue('a');
  fd->AddArray(chars);
  vtkNew<vtkIntArray> events;
  events->SetName("EventPerFrame");
  events->SetNumberOfValues(frames);
  for (vtkIdType f = 0; f < frames; ++f)
  {
    events->SetValue(f, static_cast<int>(f % 17 == 0));
  }
  fd->AddArray(events);
  vtkNew<vtkDoubleArray> unnamed;
  unnamed->InsertNextValue(-0.0);
  fd->AddArray(unnamed);
  return take;
}

vtkSmartPointer<vtkTable> MakeAnalog(vtkIdType rows, int seed)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> a;
  a->SetName("Force.Fz1");
  vtkNew<vtkFloatArray> b;
  b->SetName("EMG/1");
  vtkNew<vtkStringArray> c;
  c->SetName("Note");
  for (vtkIdType r = 0; r < rows; ++r)
  {
    a->InsertNextValue(r % 9 == 4 ? PayloadNaN() : std::sin(0.01 * (r + seed)) * 1000.0);
    b->InsertNextValue(static_cast<float>(r) / 7.0f);
    c->InsertNextValue(r % 100 == 0 ? "mark " + std::to_string(r) : "");
  }
  table->AddColumn(a);
  table->AddColumn(b);
  table->AddColumn(c);
  return table;
}

std::string CompareArrays(vtkAbstractArray* a, vtkAbstractArray* b)
{
  if (!a || !b)
  {
    return a == b ? "" : "one array is missing";
  }
  std::ostringstream why;
  const std::string label = a->GetName() ? a->GetName() : "(unnamed)";
  if (std::string(a->GetClassName()) != b->GetClassName())
  {
    why << label << ": class " << a->GetClassName() << " vs " << b->GetClassName();
  }
  else if ((a->GetName() == nullptr) != (b->GetName() == nullptr) ||
    (a->GetName() && std::string(a->GetName()) != b->GetName()))
  {
    why << label << ": name differs (" << (b->GetName() ? b->GetName() : "null") << ")";
  }
  else if (a->GetDataType() != b->GetDataType() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    why << label << ": type or shape differs";
  }
  if (!why.str().empty())
  {
    return why.str();
  }
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    const char* na = a->GetComponentName(c);
    const char* nb = b->GetComponentName(c);
    if ((na == nullptr) != (nb == nullptr) || (na && std::string(na) != nb))
    {
      return label + ": component name " + std::to_string(c) + " differs";
    }
  }
  const vtkIdType n = a->GetNumberOfValues();
  if (auto* sa = vtkStringArray::SafeDownCast(a))
  {
    auto* sb = vtkStringArray::SafeDownCast(b);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (sa->GetValue(i) != sb->GetValue(i))
      {
        return label + ": string " + std::to_string(i) + " differs";
      }
    }
    return "";
  }
  if (auto* ba = vtkBitArray::SafeDownCast(a))
  {
    auto* bb = vtkBitArray::SafeDownCast(b);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (ba->GetValue(i) != bb->GetValue(i))
      {
        return label + ": bit " + std::to_string(i) + " differs";
      }
    }
    return "";
  }
  const std::size_t bytes = static_cast<std::size_t>(n) * a->GetDataTypeSize();
  if (n > 0 && std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) != 0)
  {
    return label + ": the bytes of the values differ";
  }
  return "";
}

std::string CompareFieldData(vtkFieldData* a, vtkFieldData* b)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
  {
    return std::to_string(a->GetNumberOfArrays()) + " arrays vs " +
      std::to_string(b->GetNumberOfArrays());
  }
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    const std::string why = CompareArrays(a->GetAbstractArray(i), b->GetAbstractArray(i));
    if (!why.empty())
    {
      return "array " + std::to_string(i) + ": " + why;
    }
  }
  return "";
}

std::string CompareTakes(vtkPolyData* a, vtkPolyData* b)
{
  if (!a->GetPoints() || !b->GetPoints())
  {
    return a->GetPoints() == b->GetPoints() ? "" : "points missing";
  }
  std::string why = CompareArrays(a->GetPoints()->GetData(), b->GetPoints()->GetData());
  if (!why.empty())
  {
    return "points: " + why;
  }
  why = CompareFieldData(a->GetPointData(), b->GetPointData());
  if (!why.empty())
  {
    return "point data: " + why;
  }
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    if (a->GetPointData()->IsArrayAnAttribute(i) != b->GetPointData()->IsArrayAnAttribute(i))
    {
      return "point data: array " + std::to_string(i) + " has another attribute role";
    }
  }
  why = CompareFieldData(a->GetFieldData(), b->GetFieldData());
  return why.empty() ? "" : "field data: " + why;
}

std::string CompareTables(vtkTable* a, vtkTable* b)
{
  return CompareFieldData(a->GetRowData(), b->GetRowData());
}

std::string FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int CountEntries(const std::string& folder, const std::string& part)
{
  int count = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
  {
    count += entry.path().filename().string().find(part) != std::string::npos ? 1 : 0;
  }
  return count;
}

namespace
{
hid_t OpenWritable(const std::string& file)
{
  return H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
}
} // namespace

bool SetStringAttribute(const std::string& file, const std::string& object,
  const std::string& name, const std::string& value, bool variableLength)
{
  hid_t f = OpenWritable(file);
  if (f < 0)
  {
    return false;
  }
  hid_t o = H5Oopen(f, object.c_str(), H5P_DEFAULT);
  if (H5Aexists(o, name.c_str()) > 0)
  {
    H5Adelete(o, name.c_str());
  }
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, variableLength ? H5T_VARIABLE : std::max<std::size_t>(value.size(), 1));
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(o, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  const bool ok =
    a >= 0 && H5Awrite(a, type, variableLength ? static_cast<const void*>(&text) : text) >= 0;
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Oclose(o);
  return H5Fclose(f) >= 0 && ok;
}

bool SetInt64Attribute(const std::string& file, const std::string& object,
  const std::string& name, std::int64_t value)
{
  hid_t f = OpenWritable(file);
  if (f < 0)
  {
    return false;
  }
  hid_t o = H5Oopen(f, object.c_str(), H5P_DEFAULT);
  if (H5Aexists(o, name.c_str()) > 0)
  {
    H5Adelete(o, name.c_str());
  }
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(o, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = a >= 0 && H5Awrite(a, H5T_NATIVE_INT64, &value) >= 0;
  H5Aclose(a);
  H5Sclose(space);
  H5Oclose(o);
  return H5Fclose(f) >= 0 && ok;
}

namespace
{
// Copy the reader's attributes from one dataset to another.
void CopyAttributes(hid_t from, hid_t to)
{
  const char* names[] = { "index", "vtk_data_type", "components", "tuples", "values", "name" };
  for (const char* name : names)
  {
    if (H5Aexists(from, name) <= 0)
    {
      continue;
    }
    hid_t a = H5Aopen(from, name, H5P_DEFAULT);
    hid_t type = H5Aget_type(a);
    hid_t space = H5Aget_space(a);
    std::vector<char> buffer(H5Tget_size(type) * 4);
    H5Aread(a, type, buffer.data());
    hid_t b = H5Acreate2(to, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(b, type, buffer.data());
    H5Aclose(b);
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(a);
  }
}

bool Replace(const std::string& file, const std::string& path, std::uint64_t rows,
  std::uint64_t columns, bool write)
{
  hid_t f = OpenWritable(file);
  if (f < 0)
  {
    return false;
  }
  hid_t old = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  const std::string moved = path + "_old";
  H5Lmove(f, path.c_str(), f, moved.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[2] = { rows, columns };
  hid_t space = H5Screate_simple(2, dims, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunk[2] = { std::min<hsize_t>(rows, 1024), columns };
  H5Pset_chunk(dcpl, 2, chunk);
  hid_t d = H5Dcreate2(f, path.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  bool ok = d >= 0;
  if (ok && write)
  {
    std::vector<double> ones(rows * columns, 1.0);
    ok = H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ones.data()) >= 0;
  }
  if (old >= 0 && d >= 0)
  {
    CopyAttributes(old, d);
  }
  H5Ldelete(f, moved.c_str(), H5P_DEFAULT);
  H5Dclose(d);
  H5Dclose(old);
  H5Pclose(dcpl);
  H5Sclose(space);
  return H5Fclose(f) >= 0 && ok;
}
} // namespace

bool ReplaceWithUnwrittenDataset(
  const std::string& file, const std::string& path, std::uint64_t rows, std::uint64_t columns)
{
  return Replace(file, path, rows, columns, false);
}

bool ReplaceWithDataset(
  const std::string& file, const std::string& path, std::uint64_t rows, std::uint64_t columns)
{
  return Replace(file, path, rows, columns, true);
}

bool WritePlainHDF5(const std::string& file)
{
  hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0)
  {
    return false;
  }
  const hsize_t dims[1] = { 10 };
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t d = H5Dcreate2(f, "temperature", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT,
    H5P_DEFAULT);
  std::vector<double> values(10, 21.5);
  const bool ok = H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0;
  H5Dclose(d);
  H5Sclose(space);
  return H5Fclose(f) >= 0 && ok;
}
bool FlipByteInChunk(const std::string& file, const std::string& path, unsigned chunk)
{
  haddr_t address = HADDR_UNDEF;
  hsize_t size = 0;
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
    {
      return false;
    }
    const hid_t dataset = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    herr_t found = -1;
    if (dataset >= 0)
    {
      hsize_t offset[2];
      unsigned mask = 0;
      const hid_t space = H5Dget_space(dataset);
      found = H5Dget_chunk_info(dataset, space, chunk, offset, &mask, &address, &size);
      H5Sclose(space);
      H5Dclose(dataset);
    }
    H5Fclose(f);
    if (found < 0 || size <= 100)
    {
      return false;
    }
  }
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(address + size / 2));
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ 0x5a);
  f.seekp(static_cast<std::streamoff>(address + size / 2));
  f.write(&c, 1);
  return static_cast<bool>(f);
}
} // namespace testing
} // namespace mocap
