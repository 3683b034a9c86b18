#include "vtkMocapHDF5Writer.h"

#include "MocapAtomicFile.h"
#include "MocapHDF5File.h"
#include "MocapHDF5Kinematics.h"
#include "MocapParallel.h"
#include "MocapTakeArrays.h"
#include "vtkMocapTake.h"

#include "vtkAlgorithmOutput.h"
#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkMocapHDF5Writer);

namespace
{
namespace h5 = mocap::hdf5;

// Writes arrays into one HDF5 group, each as a dataset with the attributes that let the
// reader rebuild it exactly; link names are the array names where HDF5 allows them.
class ArrayGroupWriter
{
public:
  /// `decimal`: store float64 arrays of short decimals with format 1.1's decimal encoding.
  ArrayGroupWriter(h5::Id group, const h5::StorageOptions& options, bool decimal)
    : Group(group)
    , Options(options)
    , Decimal(decimal)
  {
  }

  /// `link`: the dataset's name, or "" to name it after the array. `derived`: not stored, only
  /// described by an empty placeholder dataset with attribute `derived` = this value.
  bool Write(vtkAbstractArray* array, int index, int attributeRole, std::string& error,
    const std::string& link = std::string(), const char* derived = nullptr)
  {
    return this->WriteAs(link.empty() ? this->LinkName(array, index) : link, array, index,
      attributeRole, error, derived);
  }

private:
  bool WriteAs(const std::string& link, vtkAbstractArray* array, int index, int attributeRole,
    std::string& error, const char* derived)
  {
    const int type = array->GetDataType();
    const int components = array->GetNumberOfComponents();
    const vtkIdType values = array->GetNumberOfValues();
    const vtkIdType tuples = array->GetNumberOfTuples();
    // A dataset of tuples x components, unless the array's value count is not a whole number
    // of tuples (possible with InsertNextValue): then one column of values.
    const bool whole = static_cast<vtkIdType>(tuples) * components == values;
    const std::uint64_t rows = whole ? tuples : values;
    const std::uint64_t columns = whole ? components : 1;
    const std::string label = "array '" + std::string(array->GetName() ? array->GetName() : "") +
      "' (" + array->GetClassName() + ")";

    h5::Handle dataset;
    h5::DecimalEncoding decimal;
    if (derived)
    {
      dataset = h5::WriteNumericDataset(
        this->Group, link, H5T_NATIVE_DOUBLE, nullptr, 0, columns, this->Options, error);
    }
    else if (auto* strings = vtkStringArray::SafeDownCast(array))
    {
      std::vector<std::string> texts(static_cast<std::size_t>(values));
      for (vtkIdType i = 0; i < values; ++i)
      {
        texts[i] = strings->GetValue(i);
      }
      dataset = h5::WriteStringDataset(this->Group, link, texts, columns, this->Options, error);
    }
    else if (auto* bits = vtkBitArray::SafeDownCast(array))
    {
      std::vector<unsigned char> bytes(static_cast<std::size_t>(values));
      for (vtkIdType i = 0; i < values; ++i)
      {
        bytes[i] = static_cast<unsigned char>(bits->GetValue(i));
      }
      dataset = h5::WriteNumericDataset(
        this->Group, link, H5T_NATIVE_UCHAR, bytes.data(), rows, columns, this->Options, error);
    }
    else if (auto* data = vtkDataArray::SafeDownCast(array))
    {
      const h5::Id nativeType = h5::NativeTypeForVTK(type);
      if (nativeType < 0)
      {
        error = label + " has data type " + std::to_string(type) + ", which is not stored";
        return false;
      }
      vtkSmartPointer<vtkDataArray> contiguous = data;
      if (!data->HasStandardMemoryLayout())
      {
        contiguous = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
        contiguous->DeepCopy(data);
      }
      // Short decimals (numbers that came from text) as integers: exact, and several times
      // smaller once deflated. Small arrays are not worth it.
      const bool tryDecimal = this->Decimal && type == VTK_DOUBLE && whole && values >= 16;
      if (tryDecimal &&
        h5::EncodeDecimal(static_cast<const double*>(contiguous->GetVoidPointer(0)), rows,
          columns, decimal))
      {
        h5::StorageOptions options = this->Options;
        options.CompressionLevel = this->Options.DecimalCompressionLevel;
        if (decimal.FitsInt32)
        {
          std::vector<std::int32_t> narrow(decimal.Deltas.begin(), decimal.Deltas.end());
          decimal.Deltas = std::vector<std::int64_t>();
          dataset = h5::WriteNumericDataset(this->Group, link, H5T_NATIVE_INT32, narrow.data(),
            rows, columns, options, error);
        }
        else
        {
          dataset = h5::WriteNumericDataset(this->Group, link, H5T_NATIVE_INT64,
            decimal.Deltas.data(), rows, columns, options, error);
        }
      }
      else
      {
        decimal.Exponents.clear();
        dataset = h5::WriteNumericDataset(this->Group, link, nativeType,
          values > 0 ? contiguous->GetVoidPointer(0) : nullptr, rows, columns, this->Options,
          error);
      }
    }
    else
    {
      error = label + " is neither a numeric nor a string array and cannot be stored";
      return false;
    }
    if (!dataset.Valid())
    {
      error = label + ": " + error;
      return false;
    }

    const h5::Id d = dataset.Get();
    bool ok = h5::WriteInt64Attribute(d, h5::schema::Index, index, error) &&
      h5::WriteInt64Attribute(d, h5::schema::VTKDataType, type, error) &&
      h5::WriteStringAttribute(
        d, h5::schema::VTKDataTypeName, array->GetDataTypeAsString(), error) &&
      h5::WriteStringAttribute(d, h5::schema::VTKClass, array->GetClassName(), error) &&
      h5::WriteInt64Attribute(d, h5::schema::Components, components, error) &&
      h5::WriteInt64Attribute(d, h5::schema::Tuples, tuples, error) &&
      h5::WriteInt64Attribute(d, h5::schema::Values, values, error);
    if (ok && array->GetName())
    {
      ok = h5::WriteStringAttribute(d, h5::schema::Name, array->GetName(), error);
    }
    if (ok && derived)
    {
      ok = h5::WriteStringAttribute(d, h5::schema::Derived, derived, error);
    }
    if (ok && !decimal.Exponents.empty())
    {
      ok = h5::WriteStringAttribute(d, h5::schema::Encoding, h5::schema::DecimalEncoding, error) &&
        h5::WriteInt64ListAttribute(d, h5::schema::DecimalExponents, decimal.Exponents, error);
    }
    if (ok && array->HasAComponentName())
    {
      std::vector<std::string> names(static_cast<std::size_t>(components));
      for (int c = 0; c < components; ++c)
      {
        const char* name = array->GetComponentName(c);
        names[c] = name ? name : "";
      }
      ok = h5::WriteStringListAttribute(d, h5::schema::ComponentNames, names, error);
    }
    if (ok && attributeRole >= 0)
    {
      ok = h5::WriteStringAttribute(d, h5::schema::Attribute,
        vtkDataSetAttributes::GetAttributeTypeAsString(attributeRole), error);
    }
    if (!ok)
    {
      error = label + ": " + error;
    }
    return ok;
  }

  std::string LinkName(vtkAbstractArray* array, int index)
  {
    std::string name = array->GetName() ? array->GetName() : "";
    if (!h5::IsValidLinkName(name) || this->Used.count(name) || name[0] == '#')
    {
      name = "#" + std::to_string(index);
    }
    while (this->Used.count(name))
    {
      name += "_";
    }
    this->Used.insert(name);
    return name;
  }

  h5::Id Group;
  h5::StorageOptions Options;
  bool Decimal = false;
  std::set<std::string> Used;
};

// The HDF5 file being written into the temporary: flushed, then closed, each checked; closed
// (and so abandoned) on every other way out.
class TemporaryFile
{
public:
  explicit TemporaryFile(h5::Id id)
    : Id(id)
  {
  }
  ~TemporaryFile()
  {
    if (this->Id >= 0)
    {
      H5Fclose(this->Id);
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  bool Valid() const { return this->Id >= 0; }
  h5::Id Get() const { return this->Id; }

  bool Close(std::string& error)
  {
    if (H5Fflush(this->Id, H5F_SCOPE_LOCAL) < 0)
    {
      error = "cannot write the file: " + h5::ErrorScope::Message();
      return false;
    }
    const h5::Id id = this->Id;
    this->Id = -1;
    if (H5Fclose(id) < 0)
    {
      error = "cannot close the temporary file: " + h5::ErrorScope::Message();
      return false;
    }
    return true;
  }

private:
  h5::Id Id = -1;
};

// `derived`: the array (by pointer) stored as a placeholder, or null.
bool WriteAttributes(h5::Id group, vtkFieldData* fd, vtkDataSetAttributes* attributes,
  const h5::StorageOptions& options, bool decimal, std::string& error,
  vtkAbstractArray* derived = nullptr)
{
  ArrayGroupWriter writer(group, options, decimal);
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = fd->GetAbstractArray(i);
    if (!array)
    {
      continue;
    }
    const int role = attributes ? attributes->IsArrayAnAttribute(i) : -1;
    if (!writer.Write(array, i, role, error, std::string(),
          array == derived ? h5::schema::BVHForwardKinematicsPortable : nullptr))
    {
      return false;
    }
  }
  return true;
}
} // namespace

vtkMocapHDF5Writer::vtkMocapHDF5Writer()
{
  this->SetNumberOfInputPorts(2);
  this->SetTakeName("take");
}

vtkMocapHDF5Writer::~vtkMocapHDF5Writer()
{
  this->SetFileName(nullptr);
  this->SetTakeName(nullptr);
}

void vtkMocapHDF5Writer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "TakeName: " << (this->TakeName ? this->TakeName : "(none)") << "\n";
  os << indent << "Mode: " << (this->Mode == AddTake ? "AddTake" : "ReplaceFile") << "\n";
  os << indent << "CompressionLevel: " << this->CompressionLevel << "\n";
  os << indent << "ChunkFrames: " << this->ChunkFrames << "\n";
  os << indent << "Compact: " << this->Compact << "\n";
  os << indent << "DecimalCompressionLevel: " << this->DecimalCompressionLevel << "\n";
}

int vtkMocapHDF5Writer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

void vtkMocapHDF5Writer::SetAnalogData(vtkTable* analog)
{
  this->SetInputData(1, analog);
}

void vtkMocapHDF5Writer::SetAnalogConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

vtkPolyData* vtkMocapHDF5Writer::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput(0));
}

void vtkMocapHDF5Writer::Fail(unsigned long code, const std::string& message)
{
  this->LastError = "cannot write '" + std::string(this->FileName ? this->FileName : "") +
    "': " + message;
  vtkErrorMacro(<< this->LastError);
  this->SetErrorCode(code);
}

void vtkMocapHDF5Writer::WriteData()
{
  this->LastError.clear();
  if (!this->FileName || !*this->FileName)
  {
    this->LastError = "no FileName was set";
    vtkErrorMacro(<< "cannot write: " << this->LastError);
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkPolyData* take = this->GetInput();
  if (!take)
  {
    this->Fail(vtkErrorCode::UnknownError, "the input is not a vtkPolyData take");
    return;
  }
  const std::string name = this->TakeName ? this->TakeName : "";
  if (!h5::IsValidLinkName(name))
  {
    this->Fail(vtkErrorCode::UnknownError,
      "take name '" + name + "' is not usable (it must be non-empty, without '/', not . or ..)");
    return;
  }
  const std::string invalid = vtkMocapTake::Validate(take);
  if (!invalid.empty())
  {
    this->Fail(vtkErrorCode::UnknownError, "the input is not a sound take: " + invalid);
    return;
  }
  vtkTable* analog = this->GetNumberOfInputConnections(1) > 0
    ? vtkTable::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  if (analog)
  {
    vtkDataSetAttributes* columns = analog->GetRowData();
    const vtkIdType rows = analog->GetNumberOfRows();
    for (int c = 0; c < columns->GetNumberOfArrays(); ++c)
    {
      vtkAbstractArray* column = columns->GetAbstractArray(c);
      if (column && column->GetNumberOfTuples() != rows)
      {
        this->Fail(vtkErrorCode::UnknownError,
          "analog column '" + std::string(column->GetName() ? column->GetName() : "") +
            "' has " + std::to_string(column->GetNumberOfTuples()) + " rows, the table " +
            std::to_string(rows));
        return;
      }
    }
  }
  if (take->GetNumberOfCells() > 0 || take->GetCellData()->GetNumberOfArrays() > 0)
  {
    vtkWarningMacro(<< "'" << this->FileName
                    << "': the take's cells and cell data are not part of a take file and are "
                       "not stored");
  }

  std::string error;
  if (!this->WriteFile(take, analog, error))
  {
    this->Fail(vtkErrorCode::CannotOpenFileError, error);
    return;
  }
  this->UpdateProgress(1.0);
}

bool vtkMocapHDF5Writer::WriteFile(vtkPolyData* take, vtkTable* analog, std::string& error)
{
  const std::string target = this->FileName;
  const std::string name = this->TakeName;
  h5::ErrorScope quiet;

  // Open the replacement first: in AddTake mode it holds the target's lock from before the
  // old file is read until the rename, so two programs adding takes take turns (issue 8).
  const bool adding = this->Mode == AddTake;
  mocap::AtomicFile atomic;
  if (!atomic.Open(target, error, adding ? mocap::AtomicFile::LockTarget : mocap::AtomicFile::NoLock))
  {
    return false;
  }

  // In AddTake mode, the takes already in the target (kept in their order; the new take
  // takes the place of one of the same name, or goes last).
  h5::Handle oldFile;
  std::vector<std::string> oldTakes;
  std::string oldVersion = "1.0";
  if (adding && atomic.TargetExisted())
  {
    std::string why;
    oldFile = h5::OpenTakeFile(atomic.Target(), oldVersion, why);
    if (!oldFile.Valid())
    {
      error = "cannot add a take to it: it " + why;
      return false;
    }
    if (!h5::ListTakes(oldFile.Get(), oldTakes, why))
    {
      error = "cannot add a take to it: " + why;
      return false;
    }
  }

  h5::Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_fclose_degree(fapl.Get(), H5F_CLOSE_STRONG);
  // The temporary is private and already locked by AtomicFile (flock); HDF5's own flock on
  // it would be refused.
  H5Pset_file_locking(fapl.Get(), false, true);
  // The 1.8 file format: every piece of metadata carries a checksum, so a damaged file is
  // reported as such by HDF5 instead of being parsed (files stay readable by HDF5 >= 1.8).
  H5Pset_libver_bounds(fapl.Get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  h5::Handle fcpl = h5::FileCreationList();
  TemporaryFile file(
    H5Fcreate(atomic.TemporaryPath().c_str(), H5F_ACC_TRUNC, fcpl.Get(), fapl.Get()));
  if (!file.Valid())
  {
    error = "cannot create the temporary file '" + atomic.TemporaryName() + "': " +
      h5::ErrorScope::Message();
    return false;
  }
  h5::Handle root(H5Gopen2(file.Get(), "/", H5P_DEFAULT));
  // Compact off writes format 1.0's layout, labelled 1.0 so that 1.0 readers read it, unless
  // the takes it keeps from an existing file are of a later version.
  const bool compact = this->Compact != 0 && this->CompressionLevel > 0;
  const std::string version = compact || (!oldTakes.empty() && oldVersion != "1.0")
    ? std::to_string(h5::FormatMajor) + "." + std::to_string(h5::FormatMinor)
    : std::string("1.0");
  if (!h5::WriteStringAttribute(root.Get(), h5::FormatVersionAttribute, version, error) ||
    !h5::WriteStringAttribute(root.Get(), "mocapvtk_writer", this->GetClassName(), error))
  {
    return false;
  }
  h5::Handle takes = h5::CreateGroup(root.Get(), h5::TakesGroup, error);
  if (!takes.Valid())
  {
    return false;
  }

  h5::StorageOptions options;
  options.CompressionLevel = this->CompressionLevel;
  options.DecimalCompressionLevel = this->DecimalCompressionLevel;
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  const int joints = vtkMocapTake::GetNumberOfJoints(take);

  auto copyOld = [&](const std::string& takeName) {
    const std::string path = std::string(h5::TakesGroup) + "/" + takeName;
    if (H5Ocopy(oldFile.Get(), path.c_str(), takes.Get(), takeName.c_str(), H5P_DEFAULT,
          H5P_DEFAULT) < 0)
    {
      error = "cannot copy take '" + takeName + "' from the existing file: " +
        h5::ErrorScope::Message();
      return false;
    }
    return true;
  };
  auto writeNew = [&]() {
    h5::Handle group = h5::CreateGroup(takes.Get(), name, error);
    if (!group.Valid())
    {
      return false;
    }
    const h5::Id g = group.Get();
    if (!h5::WriteStringAttribute(g, h5::schema::Kind, "take", error) ||
      !h5::WriteInt64Attribute(g, h5::schema::Frames, frames, error) ||
      !h5::WriteInt64Attribute(g, h5::schema::Joints, joints, error) ||
      !h5::WriteInt64Attribute(g, h5::schema::Points, take->GetNumberOfPoints(), error) ||
      !h5::WriteDoubleAttribute(
        g, h5::schema::FrameRate, vtkMocapTake::GetFrameRate(take), error) ||
      !h5::WriteDoubleAttribute(
        g, h5::schema::StartTime, vtkMocapTake::GetStartTime(take), error))
    {
      return false;
    }
    // Format 1.1+: a BVH take's points and orientations are its channels' forward kinematics;
    // when recomputing them gives the same bits, they are not stored (the reader recomputes
    // them). Only by the portable arithmetic: the libm one's bits depend on the machine.
    double scale = 1.0;
    const bool derive = compact &&
      mocap::hdf5::IsBVHForwardKinematics(
        take, mocap::bvh::SinCos::Portable, mocap::DefaultThreads(), scale);
    vtkAbstractArray* derivedOrientation =
      derive ? take->GetPointData()->GetAbstractArray(mocap::arrays::Orientation) : nullptr;
    // Points and point data: one chunk holds ChunkFrames whole frames.
    options.ChunkRows = static_cast<std::uint64_t>(this->ChunkFrames) * std::max(joints, 1);
    {
      ArrayGroupWriter points(g, options, compact);
      if (!points.Write(take->GetPoints()->GetData(), 0, -1, error, h5::schema::Points,
            derive ? h5::schema::BVHForwardKinematicsPortable : nullptr))
      {
        return false;
      }
      if (derive)
      {
        h5::Handle dataset(H5Dopen2(g, h5::schema::Points, H5P_DEFAULT));
        if (!dataset.Valid() ||
          !h5::WriteDoubleAttribute(dataset.Get(), h5::schema::LengthScale, scale, error))
        {
          return false;
        }
      }
    }
    this->UpdateProgress(0.4);
    h5::Handle pointData = h5::CreateGroup(g, h5::schema::PointData, error);
    if (!pointData.Valid() ||
      !WriteAttributes(pointData.Get(), take->GetPointData(), take->GetPointData(), options,
        compact, error, derivedOrientation))
    {
      return false;
    }
    this->UpdateProgress(0.8);
    options.ChunkRows = static_cast<std::uint64_t>(this->ChunkFrames);
    h5::Handle fieldData = h5::CreateGroup(g, h5::schema::FieldData, error);
    if (!fieldData.Valid() ||
      !WriteAttributes(fieldData.Get(), take->GetFieldData(), nullptr, options, compact, error))
    {
      return false;
    }
    if (analog)
    {
      const vtkIdType rows = analog->GetNumberOfRows();
      const vtkIdType perFrame = frames > 0 ? std::max<vtkIdType>(1, rows / frames) : 1;
      options.ChunkRows = static_cast<std::uint64_t>(this->ChunkFrames) * perFrame;
      h5::Handle columns = h5::CreateGroup(g, h5::schema::Analog, error);
      if (!columns.Valid() ||
        !h5::WriteInt64Attribute(columns.Get(), h5::schema::Rows, rows, error) ||
        !WriteAttributes(
          columns.Get(), analog->GetRowData(), analog->GetRowData(), options, compact, error))
      {
        return false;
      }
    }
    return true;
  };

  bool wrote = false;
  for (const auto& old : oldTakes)
  {
    if (old == name)
    {
      if (!writeNew())
      {
        return false;
      }
      wrote = true;
    }
    else if (!copyOld(old))
    {
      return false;
    }
  }
  if (!wrote && !writeNew())
  {
    return false;
  }
  oldFile.Reset();
  takes.Reset();
  root.Reset();
  if (!file.Close(error))
  {
    return false;
  }
  return atomic.Commit(error);
}
