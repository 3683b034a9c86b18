#include "vtkMocapGapFill.h"

#include "MocapGapFill.h"
#include "MocapTakeArrays.h"
#include "MocapBody.h"
#include "MocapTakeView.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkMocapGapFill);

namespace
{
// Segments and bone axes of a sensor rig (a take without JointParents), from its body map: the
// roles that are one sensor of the take with a parent role that is one sensor too.
void BodyMapSegments(const mocap::TakeView& view, mocap::interp::TakeArrays& take)
{
  using namespace mocap::body;
  std::vector<Role> all;
  for (int r = 0; r < RoleCount; ++r)
  {
    all.push_back(static_cast<Role>(r));
  }
  vtkNew<vtkMocapBodyMap> resolver;
  BodyMap map;
  std::string error;
  if (!resolver->Resolve(view, all, map, error) || map.Name != "sensor-rig")
  {
    // No body, or skin markers: their distances are not kept to the millimetre (on
    // PlugInC3D.c3d restoring LKNE-LANK / RKNE-RANK made Auto's 10-frame fills 24 % worse).
    return;
  }
  const auto& names = view.JointNames();
  std::array<int, RoleCount> joint;
  joint.fill(-1);
  for (int r = 0; r < RoleCount; ++r)
  {
    const PositionSource& source = map.Positions[r];
    if (source.Type != PositionSource::Points || source.Names.size() != 1 ||
        !source.Offset.isZero())
    {
      continue;
    }
    const auto it = std::find(names.begin(), names.end(), source.Names[0]);
    if (it != names.end())
    {
      joint[r] = static_cast<int>(it - names.begin());
    }
  }
  const bool rig = take.Orientations != nullptr;
  for (int r = 0; r < RoleCount; ++r)
  {
    const int parent = RoleParent(static_cast<Role>(r));
    if (joint[r] < 0 || parent < 0 || joint[parent] < 0 || joint[parent] == joint[r])
    {
      continue;
    }
    take.Segments.emplace_back(joint[parent], joint[r]);
    int axis = 0, sign = 1;
    if (rig && BoneAxis(static_cast<Role>(r), axis, sign))
    {
      mocap::interp::BoneAxisSpec bone;
      bone.Joint = joint[r];
      bone.From = joint[parent];
      bone.To = joint[r];
      bone.Axis = Eigen::Vector3d::Unit(axis) * static_cast<double>(sign);
      take.Bones.push_back(bone);
    }
  }
}
} // namespace

vtkMocapGapFill::vtkMocapGapFill()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkMocapGapFill::SetFrameRange(vtkIdType first, vtkIdType last)
{
  if (this->FrameRange[0] != first || this->FrameRange[1] != last)
  {
    this->FrameRange[0] = first;
    this->FrameRange[1] = last;
    this->Modified();
  }
}

vtkTable* vtkMocapGapFill::GetReport()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkMocapGapFill::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkMocapGapFill::RequestTake(vtkPolyData* input, const mocap::TakeView&, vtkPolyData* output,
                                 vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* report = vtkTable::GetData(outputVector, 1);
  if (!report)
  {
    vtkErrorMacro("vtkMocapGapFill has no report table on its output port 1");
    return 0;
  }
  // Own copies of the points, Valid and Orientation that the fill writes.
  vtkMocapTakeFilter::CopyForWriting(input, output);
  mocap::TakeView view;
  std::string error;
  if (!view.Bind(output, error))
  {
    vtkErrorMacro("the input is not a take: " << error);
    return 0;
  }
  mocap::interp::TakeArrays take;
  take.Frames = view.Frames();
  take.Joints = view.Joints();
  take.Positions = view.Positions().data();
  take.Orientations = view.OrientationWXYZ();
  take.Valid = view.Valid();
  take.Parents = view.Parents();
  if (this->UseBodyMap &&
      std::none_of(take.Parents.begin(), take.Parents.end(), [](int p) { return p >= 0; }))
  {
    BodyMapSegments(view, take);
  }

  mocap::interp::Settings settings;
  settings.FillMethod = static_cast<mocap::interp::Method>(this->Method);
  settings.Alpha = static_cast<mocap::interp::AlphaMode>(this->AlphaMode);
  settings.AlphaValue = this->Alpha;
  settings.MaxGap = this->MaxGap;
  settings.RestoreLengths = this->RestoreSegmentLengths;
  settings.CorrectOrientations = this->CorrectOrientations;
  settings.RangeFirst = this->FrameRange[0];
  settings.RangeLast = this->FrameRange[1];
  settings.Seed = this->Seed;
  mocap::interp::Result result;
  if (!mocap::interp::FillGaps(take, settings, result, error))
  {
    vtkErrorMacro("cannot fill the take's gaps: " << error);
    return 0;
  }
  output->GetPoints()->Modified();

  vtkNew<vtkStringArray> joint;
  joint->SetName("Joint");
  vtkNew<vtkIntArray> jointIndex;
  jointIndex->SetName("JointIndex");
  vtkNew<vtkIdTypeArray> first, last, frames;
  first->SetName("First");
  last->SetName("Last");
  frames->SetName("Frames");
  vtkNew<vtkStringArray> method;
  method->SetName("Method");
  vtkNew<vtkIntArray> filled;
  filled->SetName("Filled");
  vtkNew<vtkStringArray> note;
  note->SetName("Note");
  for (const auto& g : result.Gaps)
  {
    joint->InsertNextValue(view.JointNames()[g.Joint]);
    jointIndex->InsertNextValue(g.Joint);
    first->InsertNextValue(static_cast<vtkIdType>(g.First));
    last->InsertNextValue(static_cast<vtkIdType>(g.Last));
    frames->InsertNextValue(static_cast<vtkIdType>(g.Last - g.First + 1));
    method->InsertNextValue(g.Filled ? mocap::interp::MethodName(g.Used) : "");
    filled->InsertNextValue(g.Filled ? 1 : 0);
    note->InsertNextValue(g.Note);
  }
  report->Initialize();
  report->AddColumn(joint);
  report->AddColumn(jointIndex);
  report->AddColumn(first);
  report->AddColumn(last);
  report->AddColumn(frames);
  report->AddColumn(method);
  report->AddColumn(filled);
  report->AddColumn(note);
  vtkMocapTake::SetFieldDouble(output->GetFieldData(), "FilledSamples",
                               static_cast<double>(result.FilledSamples));
  vtkMocapTake::SetFieldDouble(output->GetFieldData(), "SkippedSamples",
                               static_cast<double>(result.SkippedSamples));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMocapGapFill::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Method: " << mocap::interp::MethodName(static_cast<mocap::interp::Method>(this->Method))
     << "\n";
  os << indent << "AlphaMode: " << this->AlphaMode << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "MaxGap: " << this->MaxGap << "\n";
  os << indent << "RestoreSegmentLengths: " << this->RestoreSegmentLengths << "\n";
  os << indent << "CorrectOrientations: " << this->CorrectOrientations << "\n";
  os << indent << "UseBodyMap: " << this->UseBodyMap << "\n";
  os << indent << "FrameRange: " << this->FrameRange[0] << " " << this->FrameRange[1] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
