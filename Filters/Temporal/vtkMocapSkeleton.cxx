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

  vtkIdType frames = 0;
  int joints = 0;
  double rate = 0.0, start = 0.0;
  if (!vtkMocapTake::GetTakeInformation(inInfo, frames, joints, rate, start))
  {
    // A source that does not publish the take keys: the whole take is needed anyway, so it is
    // brought up to date here once and its times are read from its field data.
    if (this->GetNumberOfInputConnections(0) > 0)
    {
      int port = 0;
      vtkAlgorithm* source = this->GetInputAlgorithm(0, 0, port);
      source->Update(port);
    }
    vtkPolyData* take = vtkPolyData::GetData(inInfo);
    if (take && take->GetNumberOfPoints() > 0)
    {
      frames = vtkMocapTake::GetNumberOfFrames(take);
      rate = vtkMocapTake::GetFrameRate(take);
      start = vtkMocapTake::GetStartTime(take);
    }
  }
  if (frames <= 0 || !(rate > 0.0))
  {
    return 1;
  }
  std::vector<double> times(static_cast<std::size_t>(frames));
  for (vtkIdType f = 0; f < frames; ++f)
  {
    times[f] = start + static_cast<double>(f) / rate;
  }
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
  const double rate = view.FrameRate() > 0.0 ? view.FrameRate() : 1.0;
  const vtkIdType frame =
    mocap::skeleton::FrameAtTime(requested, view.StartTime(), rate, view.Frames());
  const double time = view.StartTime() + static_cast<double>(frame) / rate;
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
