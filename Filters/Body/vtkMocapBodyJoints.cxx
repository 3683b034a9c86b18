#include "vtkMocapBodyJoints.h"

#include "MocapBody.h"
#include "MocapSampleArrays.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <new>

vtkStandardNewMacro(vtkMocapBodyJoints);

vtkMocapBodyJoints::vtkMocapBodyJoints() = default;

vtkMocapBodyJoints::~vtkMocapBodyJoints()
{
  this->SetBodyMap(nullptr);
}

void vtkMocapBodyJoints::SetBodyMap(vtkMocapBodyMap* map)
{
  if (this->BodyMap == map)
  {
    return;
  }
  if (this->BodyMap)
  {
    this->BodyMap->UnRegister(this);
  }
  this->BodyMap = map;
  if (map)
  {
    map->Register(this);
  }
  this->Modified();
}

vtkMTimeType vtkMocapBodyJoints::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->BodyMap)
  {
    t = std::max(t, this->BodyMap->GetMTime());
  }
  return t;
}

void vtkMocapBodyJoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BodyMap: " << (this->BodyMap ? "\n" : "(automatic)\n");
  if (this->BodyMap)
  {
    this->BodyMap->PrintSelf(os, indent.GetNextIndent());
  }
}

int vtkMocapBodyJoints::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

int vtkMocapBodyJoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace mocap::body;
  vtkPolyData* take = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!take || !output)
  {
    vtkErrorMacro("vtkMocapBodyJoints needs a take (vtkPolyData) on its input");
    return 0;
  }
  output->Initialize();
  mocap::TakeView view;
  std::string error;
  if (!view.Bind(take, error))
  {
    vtkErrorMacro("input is not a take: " << error);
    return 0;
  }
  vtkSmartPointer<vtkMocapBodyMap> bodyMap = this->BodyMap;
  if (!bodyMap)
  {
    bodyMap = vtkSmartPointer<vtkMocapBodyMap>::New();
  }
  std::vector<Role> all;
  for (int r = 0; r < RoleCount; ++r)
  {
    all.push_back(static_cast<Role>(r));
  }
  mocap::body::BodyMap map;
  const Eigen::Vector3d up = UpVector(vtkMocapTake::GetUpAxis(take));
  if (!bodyMap->Resolve(view, all, map, error) ||
    !ResolveRestPoseAlignments(view, map, up, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const auto missing = MissingRoles(map, all);
  std::vector<Role> lacking;
  for (Role r : missing)
  {
    if (!map.HasRole(r)) // a Waist or Back without its frame still has a position
    {
      lacking.push_back(r);
    }
  }
  const bool withOrientation = map.Frames[0].Type != FrameSource::None ||
    map.Frames[1].Type != FrameSource::None || view.HasOrientation();
  const vtkIdType frames = view.Frames();
  if (!vtkMocapTake::Initialize(output, frames, RoleCount, withOrientation, false))
  {
    vtkErrorMacro("cannot allocate a body take of " << frames << " frames");
    return 0;
  }
  this->UpdateProgress(0.1);
  auto* points = vtkDoubleArray::SafeDownCast(output->GetPoints()->GetData());
  auto* valid = vtkUnsignedCharArray::SafeDownCast(
    output->GetPointData()->GetArray(mocap::arrays::Valid));
  auto* orientation = withOrientation ? vtkDoubleArray::SafeDownCast(
                                          output->GetPointData()->GetArray(mocap::arrays::Orientation))
                                      : nullptr;
  if (!points || !valid || (withOrientation && !orientation))
  {
    vtkErrorMacro("the body take's arrays are not of the expected types");
    output->Initialize();
    return 0;
  }
  if (!BodyJoints(view, map, MetresPerUnit(vtkMocapTake::GetUnits(take)), up,
        points->GetPointer(0), orientation ? orientation->GetPointer(0) : nullptr,
        valid->GetPointer(0), error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(0.9);
  for (int r = 0; r < RoleCount; ++r)
  {
    vtkMocapTake::SetJoint(output, r, RoleName(static_cast<Role>(r)), RoleParent(static_cast<Role>(r)));
  }
  vtkMocapTake::SetFrameRate(output, view.FrameRate());
  vtkMocapTake::SetStartTime(output, view.StartTime());
  vtkMocapTake::SetUnits(output, vtkMocapTake::GetUnits(take));
  vtkMocapTake::SetUpAxis(output, vtkMocapTake::GetUpAxis(take));
  vtkFieldData* in = take->GetFieldData();
  for (const char* name : { mocap::arrays::SourceFormat, mocap::arrays::SourceFile })
  {
    if (vtkAbstractArray* a = in->GetAbstractArray(name))
    {
      output->GetFieldData()->AddArray(a);
    }
  }
  vtkMocapTake::SetFieldString(output->GetFieldData(), "BodyMap", map.Name);
  vtkMocapTake::SetFieldString(output->GetFieldData(), "MissingRoles", JoinRoleNames(lacking));
  if (!lacking.empty())
  {
    std::string why;
    for (Role r : lacking)
    {
      why += (why.empty() ? "" : "; ") + std::string(RoleName(r)) + ": " +
        map.Notes[static_cast<int>(r)];
    }
    vtkWarningMacro("body map " << map.Name << ": roles " << JoinRoleNames(lacking)
                                << " cannot be computed (Valid 0): " << why);
  }
  this->UpdateProgress(1.0);
  return 1;
}
