#include "vtkMocapJointLimits.h"

#include "MocapBody.h"
#include "MocapJointLimits.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkMocapJointLimits);

vtkMocapJointLimits::vtkMocapJointLimits()
{
  this->SetNumberOfOutputPorts(2);
}

vtkTable* vtkMocapJointLimits::GetReport()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkMocapJointLimits::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkMocapJointLimits::RequestTake(vtkPolyData* input, const mocap::TakeView&,
                                     vtkPolyData* output, vtkInformationVector**,
                                     vtkInformationVector* outputVector)
{
  namespace k = mocap::kinematics;
  vtkTable* report = vtkTable::GetData(outputVector, 1);
  std::string error;
  if (!report)
  {
    vtkErrorMacro("vtkMocapJointLimits has no report table on its output port 1");
    return 0;
  }
  k::LimitTable table = k::DefaultLimits();
  if (!this->LimitsFile.empty())
  {
    std::ifstream in(this->LimitsFile, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in || !k::ApplyLimitOverrides(text.str(), table, error))
    {
      vtkErrorMacro(<< this->LimitsFile << ": "
                    << (error.empty() ? std::string("cannot read the file") : error));
      return 0;
    }
  }
  vtkMocapTakeFilter::CopyForWriting(input, output);
  mocap::TakeView view;
  if (!view.Bind(output, error) || !view.HasOrientation())
  {
    vtkErrorMacro("joint limits need a skeleton take with orientations"
                  << (error.empty() ? "" : ": " + error));
    return 0;
  }
  using mocap::body::Role;
  mocap::body::BodyMap map;
  if (!mocap::body::ChooseBuiltinMap(
        view.JointNames(), true, { Role::Waist, Role::Back, Role::LeftHip, Role::RightHip },
        mocap::body::SensorRigOffsets(), mocap::body::MarkerSetSettings(), map, error))
  {
    vtkErrorMacro("cannot find the body's segments in this skeleton: " << error);
    return 0;
  }
  std::array<int, k::RoleOrderCount> roles;
  for (int i = 0; i < k::RoleOrderCount; ++i)
  {
    Role role;
    roles[i] = -1;
    if (mocap::body::RoleFromName(k::RoleOrder[i], role) && map.HasRole(role))
    {
      const auto& source = map.Positions[static_cast<int>(role)];
      if (source.Type == mocap::body::PositionSource::Points && source.Names.size() == 1)
      {
        roles[i] = view.JointIndex(source.Names[0]);
      }
    }
  }
  k::SegmentFrames frames;
  k::SkeletonSegments segments;
  if (!k::SkeletonFrames(view, roles, frames, error, &segments))
  {
    vtkErrorMacro("cannot find the body's segments in this skeleton: " << error);
    return 0;
  }
  k::SkeletonArrays arrays;
  arrays.Frames = view.Frames();
  arrays.Joints = view.Joints();
  arrays.Positions = view.Positions().data();
  arrays.Orientations = view.OrientationWXYZ();
  arrays.Valid = view.Valid();
  arrays.Parents = view.Parents();
  long long clampedSamples = 0;
  const std::vector<k::Clamp> clamps = k::ClampSkeleton(arrays, table, segments, clampedSamples);
  output->GetPoints()->Modified();

  vtkNew<vtkIdTypeArray> frame;
  frame->SetName("frame");
  vtkNew<vtkStringArray> joint, angle;
  joint->SetName("joint");
  angle->SetName("angle");
  vtkNew<vtkDoubleArray> value, limit, degrees, rotation;
  value->SetName("value");
  limit->SetName("limit");
  degrees->SetName("degrees");
  rotation->SetName("rotation");
  const char* components[3] = { "flexion", "abduction", "rotation" };
  for (const auto& c : clamps)
  {
    frame->InsertNextValue(static_cast<vtkIdType>(c.Frame));
    joint->InsertNextValue(k::JointName(c.Which));
    angle->InsertNextValue(components[c.Component]);
    value->InsertNextValue(c.Value);
    limit->InsertNextValue(c.Limit);
    degrees->InsertNextValue(std::abs(c.Value - c.Limit));
    rotation->InsertNextValue(c.Rotation);
  }
  report->Initialize();
  report->AddColumn(frame);
  report->AddColumn(joint);
  report->AddColumn(angle);
  report->AddColumn(value);
  report->AddColumn(limit);
  report->AddColumn(degrees);
  report->AddColumn(rotation);
  vtkMocapTake::SetFieldDouble(output->GetFieldData(), "ClampedSamples",
                               static_cast<double>(clampedSamples));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMocapJointLimits::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LimitsFile: " << this->LimitsFile << "\n";
}
