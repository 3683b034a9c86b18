#include "MocapTakeView.h"

#include "MocapTakeArrays.h"

#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <sstream>

namespace mocap
{
namespace
{
std::string Describe(const char* what, vtkIdType have, vtkIdType want)
{
  std::ostringstream s;
  s << what << " has " << have << " tuples, expected " << want;
  return s.str();
}

// Finds the first joint whose parent chain does not reach a root within J steps.
int FindCycle(const std::vector<int>& parents)
{
  const int joints = static_cast<int>(parents.size());
  for (int j = 0; j < joints; ++j)
  {
    int k = j;
    int steps = 0;
    while (k >= 0 && steps <= joints)
    {
      k = parents[k];
      ++steps;
    }
    if (k >= 0)
    {
      return j;
    }
  }
  return -1;
}
} // namespace

bool TakeView::Bind(vtkPolyData* take, std::string& error)
{
  *this = TakeView();
  auto fail = [&](const std::string& message) {
    error = message;
    *this = TakeView();
    return false;
  };
  if (!take)
  {
    return fail("no take (null vtkPolyData)");
  }
  vtkFieldData* fd = take->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::JointNames));
  if (!names)
  {
    return fail("take has no JointNames string array in its field data");
  }
  auto* parents = vtkIntArray::SafeDownCast(fd->GetAbstractArray(arrays::JointParents));
  if (!parents)
  {
    return fail("take has no JointParents int array in its field data");
  }
  const vtkIdType joints = names->GetNumberOfValues();
  if (parents->GetNumberOfValues() != joints)
  {
    std::ostringstream s;
    s << "take has " << joints << " JointNames but " << parents->GetNumberOfValues()
      << " JointParents";
    return fail(s.str());
  }
  vtkPoints* points = take->GetPoints();
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  if (n > 0 && points->GetDataType() != VTK_DOUBLE)
  {
    return fail("take points are not double precision");
  }
  if (joints == 0 ? n != 0 : n % joints != 0)
  {
    std::ostringstream s;
    s << "take has " << n << " points, which is not frames x joints for " << joints
      << " joints (a filter that rebuilds points, such as vtkCleanPolyData, breaks the "
         "frame-major layout)";
    return fail(s.str());
  }
  // A take with no joints has no points to count its frames by: its FrameTimes do.
  auto* frameTimes = fd->GetAbstractArray("FrameTimes");
  this->NumberOfFrames =
    joints == 0 ? (frameTimes ? frameTimes->GetNumberOfTuples() : 0) : n / joints;

  this->Names.resize(joints);
  this->ParentIndices.resize(joints);
  for (vtkIdType j = 0; j < joints; ++j)
  {
    this->Names[j] = names->GetValue(j);
    const int p = parents->GetValue(j);
    if (p < -1 || p >= joints || p == j)
    {
      std::ostringstream s;
      s << "joint " << j << " (" << this->Names[j] << ") has parent " << p
        << ", which is not -1 or another joint in [0, " << joints << ")";
      return fail(s.str());
    }
    this->ParentIndices[j] = p;
  }
  const int cyclic = FindCycle(this->ParentIndices);
  if (cyclic >= 0)
  {
    std::ostringstream s;
    s << "joint " << cyclic << " (" << this->Names[cyclic]
      << ") is on a cycle of JointParents: the hierarchy must be a forest";
    return fail(s.str());
  }

  this->Rate = vtkMocapTake::GetFieldDouble(fd, arrays::FrameRate, 0.0);
  if (!(this->Rate > 0.0) || !std::isfinite(this->Rate))
  {
    std::ostringstream s;
    s << "take FrameRate is " << this->Rate << "; it must be a positive number";
    return fail(s.str());
  }
  this->Start = vtkMocapTake::GetFieldDouble(fd, arrays::StartTime, 0.0);
  if (!std::isfinite(this->Start))
  {
    return fail("take StartTime is not finite");
  }

  vtkPointData* pd = take->GetPointData();
  auto* valid = vtkUnsignedCharArray::SafeDownCast(pd->GetAbstractArray(arrays::Valid));
  if (!valid)
  {
    return fail("take has no Valid unsigned char array in its point data");
  }
  if (valid->GetNumberOfTuples() != n || valid->GetNumberOfComponents() != 1)
  {
    return fail(Describe("Valid array", valid->GetNumberOfTuples(), n));
  }
  if (vtkAbstractArray* o = pd->GetAbstractArray(arrays::Orientation))
  {
    auto* orientation = vtkDoubleArray::SafeDownCast(o);
    if (!orientation || orientation->GetNumberOfComponents() != 4)
    {
      return fail("Orientation array must be a 4-component double array (w, x, y, z)");
    }
    if (orientation->GetNumberOfTuples() != n)
    {
      return fail(Describe("Orientation array", orientation->GetNumberOfTuples(), n));
    }
    this->OrientationData = orientation->GetPointer(0);
  }
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(a);
    if (array->GetNumberOfTuples() != n)
    {
      std::string what = std::string("point data array ") +
        (array->GetName() ? array->GetName() : "(unnamed)");
      return fail(Describe(what.c_str(), array->GetNumberOfTuples(), n));
    }
  }
  this->PointData =
    n > 0 ? vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0) : nullptr;
  this->ValidData = valid->GetPointer(0);
  return true;
}

int TakeView::JointIndex(const std::string& name) const
{
  for (size_t j = 0; j < this->Names.size(); ++j)
  {
    if (this->Names[j] == name)
    {
      return static_cast<int>(j);
    }
  }
  return -1;
}
} // namespace mocap
