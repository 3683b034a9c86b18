// A hand-built skeleton take for the kinematics tests: CMU joint names, facing +Z with Y up
// (the subject's right is -X), rest pose with the arms down. Each frame is given as a list of
// (joint, degrees) local rotations about the world X axis (positive swings a limb that hangs
// down backwards: knee flexion, elbow extension, shoulder extension).
#ifndef MocapPoseTake_h
#define MocapPoseTake_h

#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace mocap
{
namespace testing
{
inline vtkSmartPointer<vtkPolyData> MakePoseTake(
  const std::vector<std::map<std::string, double>>& poses)
{
  struct J
  {
    const char* Name;
    int Parent;
    Eigen::Vector3d Offset;
  };
  const std::vector<J> joints = {
    { "Hips", -1, { 0, 100, 0 } },       { "Spine1", 0, { 0, 20, 0 } },
    { "Head", 1, { 0, 40, 0 } },         { "LeftUpLeg", 0, { 10, -5, 0 } },
    { "LeftLeg", 3, { 0, -45, 0 } },     { "LeftFoot", 4, { 0, -45, 0 } },
    { "RightUpLeg", 0, { -10, -5, 0 } }, { "RightLeg", 6, { 0, -45, 0 } },
    { "RightFoot", 7, { 0, -45, 0 } },   { "LeftArm", 1, { 18, 15, 0 } },
    { "LeftForeArm", 9, { 0, -30, 0 } }, { "LeftHand", 10, { 0, -25, 0 } },
    { "RightArm", 1, { -18, 15, 0 } },   { "RightForeArm", 12, { 0, -30, 0 } },
    { "RightHand", 13, { 0, -25, 0 } }
  };
  const int n = static_cast<int>(joints.size());
  const auto frames = static_cast<vtkIdType>(poses.size());
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, frames, n, true);
  vtkMocapTake::SetFrameRate(take, 100.0);
  for (int j = 0; j < n; ++j)
  {
    vtkMocapTake::SetJoint(take, j, joints[j].Name, joints[j].Parent);
  }
  mocap::TakeView view;
  std::string error;
  view.Bind(take, error);
  for (vtkIdType f = 0; f < frames; ++f)
  {
    std::vector<Eigen::Quaterniond> global(n);
    for (int j = 0; j < n; ++j)
    {
      Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
      const auto it = poses[f].find(joints[j].Name);
      if (it != poses[f].end())
      {
        local =
          Eigen::AngleAxisd(it->second * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitX());
      }
      const int p = joints[j].Parent;
      global[j] = p < 0 ? local : global[p] * local;
      const Eigen::Vector3d x = p < 0
        ? joints[j].Offset
        : Eigen::Vector3d(view.Position(f, p) + global[p] * joints[j].Offset);
      view.Position(f, j) = x;
      view.SetOrientation(f, j, global[j]);
    }
  }
  return take;
}
} // namespace testing
} // namespace mocap

#endif
