#include "vtkMocapSkeleton.h"

#include "MocapSkeletonKernels.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <vector>

vtkStandardNewMacro(vtkMocapSkeleton);

namespace
{
// The take's frame times: field data `FrameTimes` when it holds one increasing finite time per
// frame, else StartTime + f / FrameRate. Empty when the take has no frames or no rate.
std::vector<double> FrameTimesOf(vtkPolyData* take)
{
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  const double rate = vtkMocapTake::GetFrameRate(take);
  const double start = vtkMocapTake::GetStartTime(take);
  std::vector<double> times;
  if (frames <= 0)
  {
    return times;
  }
  auto* own =
    vtkDataArray::SafeDownCast(take->GetFieldData()->GetAbstractArray(mocap::arrays::FrameTimes));
  if (own && own->GetNumberOfTuples() == frames && own->GetNumberOfComponents() == 1)
  {
    times.resize(static_cast<std::size_t>(frames));
    for (vtkIdType f = 0; f < frames; ++f)
    {
      times[f] = own->GetComponent(f, 0);
    }
    if (mocap::skeleton::AreFrameTimes(times.data(), frames))
    {
      return times;
    }
    times.clear();
  }
  if (!(rate > 0.0))
  {
    return times;
  }
  times.resize(static_cast<std::size_t>(frames));
  for (vtkIdType f = 0; f < frames; ++f)
  {
    times[f] = start + static_cast<double>(f) / rate;
  }
  return times;
}
} // namespace

int vtkMocapSkeleton::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMocapSkeleton::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  outInfo->Remove(SDDP::TIME_STEPS());
  outInfo->Remove(SDDP::TIME_RANGE());

  // The whole take is needed for any time, and its own frame times (field data `FrameTimes`,
  // e.g. a TRC whose rows keep irregular times) are only in the data: bring the source up to
  // date here, once (a later time request does not re-execute it).
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    int port = 0;
    vtkAlgorithm* source = this->GetInputAlgorithm(0, 0, port);
    source->Update(port);
  }
  vtkPolyData* take = vtkPolyData::GetData(inInfo);
  std::vector<double> times;
  if (take && take->GetNumberOfPoints() > 0)
  {
    times = FrameTimesOf(take);
  }
  else
  {
    // No data (a source that failed, or one that only publishes the take keys): the keys.
    vtkIdType frames = 0;
    int joints = 0;
    double rate = 0.0, start = 0.0;
    if (vtkMocapTake::GetTakeInformation(inInfo, frames, joints, rate, start) && frames > 0 &&
      rate > 0.0)
    {
      times.resize(static_cast<std::size_t>(frames));
      for (vtkIdType f = 0; f < frames; ++f)
      {
        times[f] = start + static_cast<double>(f) / rate;
      }
    }
  }
  if (times.empty())
  {
    return 1;
  }
  const vtkIdType frames = static_cast<vtkIdType>(times.size());
  outInfo->Set(SDDP::TIME_STEPS(), times.data(), static_cast<int>(frames));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(SDDP::TIME_RANGE(), range, 2);
  return 1;
}

int vtkMocapSkeleton::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole take is upstream's one and only output: asking it for a time would make a
  // time-aware source re-execute on every scrub.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  return 1;
}

int vtkMocapSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* take = vtkPolyData::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error))
  {
    vtkErrorMacro("input is not a take: " << (take ? error : std::string("no input")));
    return 0;
  }
  if (view.Frames() == 0)
  {
    vtkErrorMacro("the take has no frames");
    return 0;
  }
  double requested = view.StartTime();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    requested = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  // Scrubbing re-executes this filter only: the times are recomputed when the take changes.
  if (this->TimesTake != take || this->TimesStamp != take->GetMTime())
  {
    this->Times = FrameTimesOf(take);
    this->TimesTake = take;
    this->TimesStamp = take->GetMTime();
  }
  const std::vector<double>& times = this->Times;
  vtkIdType frame = 0;
  double time = view.StartTime();
  if (static_cast<vtkIdType>(times.size()) == view.Frames())
  {
    frame = mocap::skeleton::FrameAtTime(requested, times.data(), view.Frames());
    time = times[frame];
  }
  const int joints = view.Joints();

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(joints);
  vtkNew<vtkUnsignedCharArray> valid, side, head;
  valid->SetName(mocap::arrays::Valid);
  side->SetName("Side");
  head->SetName("Head");
  vtkNew<vtkStringArray> names;
  names->SetName("JointName");
  vtkNew<vtkIntArray> index;
  index->SetName("JointIndex");
  for (auto* a : { valid.Get(), side.Get(), head.Get() })
  {
    a->SetNumberOfValues(joints);
  }
  names->SetNumberOfValues(joints);
  index->SetNumberOfValues(joints);
  bool headFound = false;
  for (int j = 0; j < joints; ++j)
  {
    const auto p = view.Position(frame, j);
    points->SetPoint(j, p[0], p[1], p[2]);
    valid->SetValue(j, view.Valid(frame, j));
    const std::string& name = view.JointNames()[j];
    names->SetValue(j, name);
    index->SetValue(j, j);
    side->SetValue(j, mocap::skeleton::JointSide(name));
    const bool isHead = !headFound && mocap::skeleton::IsHeadName(name);
    headFound = headFound || isHead;
    head->SetValue(j, isHead ? 1 : 0);
  }
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  if (view.HasOrientation())
  {
    vtkNew<vtkDoubleArray> orientation;
    orientation->SetName(mocap::arrays::Orientation);
    orientation->SetNumberOfComponents(4);
    orientation->SetNumberOfTuples(joints);
    const double* q = view.OrientationWXYZ() + 4 * view.Index(frame, 0);
    std::copy(q, q + 4 * joints, orientation->GetPointer(0));
    pd->AddArray(orientation);
  }
  pd->SetScalars(valid);
  if (this->PointNames)
  {
    pd->AddArray(names);
  }
  pd->AddArray(index);
  pd->AddArray(side);
  pd->AddArray(head);

  vtkNew<vtkCellArray> lines;
  for (const auto& bone : mocap::skeleton::Bones(view.Parents().data(), joints))
  {
    if (!this->KeepMissingBones &&
      (view.Valid(frame, bone.first) == mocap::Missing ||
        view.Valid(frame, bone.second) == mocap::Missing))
    {
      continue;
    }
    const vtkIdType ends[2] = { bone.first, bone.second };
    lines->InsertNextCell(2, ends);
  }
  output->SetLines(lines);

  vtkFieldData* in = take->GetFieldData();
  vtkFieldData* fd = output->GetFieldData();
  for (const char* name :
    { mocap::arrays::FrameRate, mocap::arrays::StartTime, mocap::arrays::Units,
      mocap::arrays::UpAxis, mocap::arrays::JointNames, mocap::arrays::JointParents })
  {
    if (vtkAbstractArray* a = in->GetAbstractArray(name))
    {
      fd->AddArray(a);
    }
  }
  vtkNew<vtkIdTypeArray> frameArray;
  frameArray->SetName("Frame");
  frameArray->InsertNextValue(frame);
  fd->AddArray(frameArray);
  vtkMocapTake::SetFieldDouble(fd, "Time", time);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  this->LastFrame = frame;
  return 1;
}

void vtkMocapSkeleton::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KeepMissingBones: " << this->KeepMissingBones << "\n";
  os << indent << "PointNames: " << this->PointNames << "\n";
  os << indent << "LastFrame: " << this->LastFrame << "\n";
}
