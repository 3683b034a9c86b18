#include "vtkMocapBVHReader.h"

#include "MocapBVHKinematics.h"
#include "MocapBVHParser.h"
#include "MocapMappedFile.h"
#include "MocapSampleArrays.h"
#include "MocapTakeArrays.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

vtkStandardNewMacro(vtkMocapBVHReader);

void vtkMocapBVHReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileUnits: " << this->FileUnits << "\n";
}

bool vtkMocapBVHReader::ReadInformation(const std::string& fileName, TakeInformation& information)
{
  // The hierarchy and the MOTION header are in the first megabytes of any BVH file; when they
  // are not, or the header claims more frames than the file could hold, the whole file is read
  // (which also gives the precise message).
  std::string head;
  bool wholeFile = false;
  if (!this->ReadPrefix(fileName, 4 << 20, head, wholeFile))
  {
    return false;
  }
  mocap::bvh::Document doc;
  std::string error;
  const bool ok = mocap::bvh::ParseHeader(head.data(), head.size(), doc, error);
  std::error_code ec;
  const double size = static_cast<double>(std::filesystem::file_size(fileName, ec));
  // a motion value takes at least two bytes (a digit and a separator)
  const double plausible = ok ? size / (2.0 * doc.ChannelCount) : 0.0;
  if (wholeFile || !ok || doc.DeclaredFrames < 1 ||
    static_cast<double>(doc.DeclaredFrames) > plausible)
  {
    return this->Superclass::ReadInformation(fileName, information);
  }
  information.Frames = static_cast<vtkIdType>(doc.DeclaredFrames);
  information.Joints = static_cast<int>(doc.Joints.size());
  information.FrameRate = doc.FrameRate();
  information.StartTime = 0.0;
  return true;
}

bool vtkMocapBVHReader::ReadData(
  const std::string& file, vtkPolyData* output, const std::vector<vtkDataObject*>&)
{
  double lengthScale = 1.0;
  std::string units = this->FileUnits;
  const std::string outputUnits = this->OutputUnits ? this->OutputUnits : "";
  if (!outputUnits.empty() && outputUnits != this->FileUnits)
  {
    const double from = vtkMocapTake::MillimetresPerUnit(this->FileUnits);
    const double to = vtkMocapTake::MillimetresPerUnit(outputUnits);
    if (to == 0.0)
    {
      return this->Fail(
        UnitsError, "unknown OutputUnits '" + outputUnits + "' (use mm, cm, m, in or ft)");
    }
    if (from == 0.0)
    {
      return this->Fail(UnitsError,
        this->FileUnits.empty()
          ? "BVH files do not record their length unit: set FileUnits (--file-units in the "
            "programs: mm, cm, m, in or ft) to convert to " + outputUnits
          : "unknown FileUnits '" + this->FileUnits + "' (use mm, cm, m, in or ft)");
    }
    lengthScale = from / to;
    units = outputUnits;
  }

  mocap::MappedFile mapped;
  std::string error;
  if (!mapped.Open(file, error))
  {
    return this->Fail(vtkErrorCode::CannotOpenFileError, error);
  }
  mocap::bvh::Document doc;
  if (!mocap::bvh::ParseStructure(mapped.Data(), mapped.Size(), doc, error))
  {
    return this->Fail(vtkErrorCode::FileFormatError, error);
  }
  for (const std::string& warning : doc.Warnings)
  {
    this->Warn(warning);
  }
  this->UpdateProgress(0.05);

  const int threads = this->GetEffectiveThreads();
  const vtkIdType frames = static_cast<vtkIdType>(doc.Frames());
  const int joints = static_cast<int>(doc.Joints.size());

  vtkNew<vtkDoubleArray> motion;
  motion->SetName("BVH:Motion");
  try
  {
    mocap::AllocateSamples(motion, doc.ChannelCount, frames);
  }
  catch (const std::bad_alloc&)
  {
    return this->Fail(OutOfMemoryError, "not enough memory for the motion rows");
  }
  if (!mocap::bvh::ParseMotion(mapped.Data(), mapped.Size(), doc, motion->GetPointer(0), threads,
                               error, this->ProgressRange(0.05, 0.65)))
  {
    return this->Fail(vtkErrorCode::FileFormatError, error);
  }
  // The text is no longer needed: unmapping it before the take is allocated keeps the peak
  // memory at the take's own arrays.
  mapped.Close();

  vtkNew<vtkPolyData> take;
  // Forward kinematics writes every position and orientation; only Valid needs filling.
  if (!vtkMocapTake::Initialize(take, frames, joints, true, false))
  {
    return this->Fail(OutOfMemoryError, "too many frames x joints");
  }
  auto* positions = vtkDoubleArray::SafeDownCast(take->GetPoints()->GetData());
  auto* orientations =
    vtkDoubleArray::SafeDownCast(take->GetPointData()->GetArray(mocap::arrays::Orientation));
  auto* valid = vtkUnsignedCharArray::SafeDownCast(
    take->GetPointData()->GetAbstractArray(mocap::arrays::Valid));
  std::fill_n(valid->GetPointer(0), valid->GetNumberOfTuples(),
              static_cast<unsigned char>(mocap::Measured));
  mocap::bvh::ForwardKinematics(doc, motion->GetPointer(0), static_cast<std::size_t>(frames),
                                lengthScale, positions->GetPointer(0), orientations->GetPointer(0),
                                threads);
  this->UpdateProgress(0.95);

  vtkNew<vtkDoubleArray> offsets;
  offsets->SetName("BVH:Offsets");
  offsets->SetNumberOfComponents(3);
  offsets->SetNumberOfTuples(joints);
  vtkNew<vtkStringArray> channels;
  channels->SetName("BVH:Channels");
  channels->SetNumberOfValues(joints);
  vtkNew<vtkUnsignedCharArray> endSites;
  endSites->SetName("BVH:EndSite");
  endSites->SetNumberOfValues(joints);
  for (int j = 0; j < joints; ++j)
  {
    const mocap::bvh::Joint& joint = doc.Joints[j];
    vtkMocapTake::SetJoint(take, j, joint.Name, joint.Parent);
    offsets->SetTypedTuple(j, joint.Offset);
    std::string names;
    for (auto c : joint.Channels)
    {
      names += (names.empty() ? "" : " ") + std::string(mocap::bvh::ChannelName(c));
    }
    channels->SetValue(j, names);
    endSites->SetValue(j, joint.EndSite ? 1 : 0);
  }
  vtkFieldData* fd = take->GetFieldData();
  fd->AddArray(offsets);
  fd->AddArray(channels);
  fd->AddArray(endSites);
  fd->AddArray(motion);
  vtkMocapTake::SetFieldString(fd, "BVH:FrameTime", doc.FrameTimeText);
  vtkMocapTake::SetFieldString(fd, "BVH:FileUnits", this->FileUnits);
  vtkMocapTake::SetFrameRate(take, doc.FrameRate());
  vtkMocapTake::SetStartTime(take, 0.0);
  vtkMocapTake::SetUnits(take, units);
  vtkMocapTake::SetUpAxis(take, "Y");
  vtkMocapTake::SetSource(take, "BVH", file);
  output->ShallowCopy(take);
  return true;
}

std::string vtkMocapBVHReader::GetSettingsKey()
{
  return this->Superclass::GetSettingsKey() + "|FileUnits=" + this->FileUnits;
}
