#include "MocapHDF5Kinematics.h"

#include "MocapBVHKinematics.h"
#include "MocapBVHParser.h"
#include "MocapTakeArrays.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

namespace mocap
{
namespace hdf5
{
namespace
{
constexpr const char* MotionName = "BVH:Motion";
constexpr const char* OffsetsName = "BVH:Offsets";
constexpr const char* ChannelsName = "BVH:Channels";
constexpr const char* EndSiteName = "BVH:EndSite";

struct Inputs
{
  bvh::Document Doc;
  const double* Motion = nullptr;
  double* Points = nullptr;
  double* Orientations = nullptr;
  std::size_t Frames = 0;
};

vtkDoubleArray* DoubleArray(vtkFieldData* fd, const char* name, int components, vtkIdType tuples)
{
  auto* array = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(name));
  if (!array || array->GetNumberOfComponents() != components ||
    array->GetNumberOfTuples() != tuples || !array->HasStandardMemoryLayout())
  {
    return nullptr;
  }
  return array;
}

// The hierarchy and the buffers of `take`, each checked; false with `error` naming what is
// missing or inconsistent.
bool Gather(vtkPolyData* take, Inputs& in, std::string& error)
{
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  const int joints = vtkMocapTake::GetNumberOfJoints(take);
  vtkFieldData* fd = take->GetFieldData();
  auto* channels = vtkStringArray::SafeDownCast(fd->GetAbstractArray(ChannelsName));
  auto* endSites = vtkDataArray::SafeDownCast(fd->GetAbstractArray(EndSiteName));
  vtkDoubleArray* offsets = DoubleArray(fd, OffsetsName, 3, joints);
  vtkDataArray* parents = vtkDataArray::SafeDownCast(fd->GetAbstractArray(arrays::JointParents));
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::JointNames));
  if (frames < 1 || joints < 1 || !channels || channels->GetNumberOfValues() != joints ||
    !endSites || endSites->GetNumberOfTuples() != joints || !offsets || !parents ||
    parents->GetNumberOfTuples() != joints || !names || names->GetNumberOfValues() != joints)
  {
    error = "the BVH field data (BVH:Channels, BVH:EndSite, BVH:Offsets, JointParents, "
            "JointNames: one value per joint) is missing or of the wrong size";
    return false;
  }
  in.Doc = bvh::Document();
  in.Doc.Joints.resize(static_cast<std::size_t>(joints));
  int count = 0;
  for (int j = 0; j < joints; ++j)
  {
    bvh::Joint& joint = in.Doc.Joints[j];
    joint.Name = names->GetValue(j);
    const double parent = parents->GetComponent(j, 0);
    if (!(parent >= -1 && parent < j) || parent != std::floor(parent))
    {
      error = "JointParents[" + std::to_string(j) + "] = " + std::to_string(parent) +
        " is not an earlier joint";
      return false;
    }
    joint.Parent = static_cast<int>(parent);
    offsets->GetTypedTuple(j, joint.Offset);
    joint.EndSite = endSites->GetComponent(j, 0) != 0;
    joint.FirstChannel = count;
    std::istringstream words(channels->GetValue(j));
    std::string word;
    while (words >> word)
    {
      int c = 0;
      while (c < 6 && word != bvh::ChannelName(static_cast<bvh::Channel>(c)))
      {
        ++c;
      }
      if (c == 6)
      {
        error = "BVH:Channels[" + std::to_string(j) + "] has an unknown channel '" + word + "'";
        return false;
      }
      joint.Channels.push_back(static_cast<bvh::Channel>(c));
    }
    count += static_cast<int>(joint.Channels.size());
  }
  in.Doc.ChannelCount = count;
  vtkDoubleArray* motion = DoubleArray(fd, MotionName, count, frames);
  if (count < 1 || !motion)
  {
    error = std::string(MotionName) + " is missing or is not " + std::to_string(frames) +
      " frames x " + std::to_string(count) + " channels of doubles";
    return false;
  }
  in.Motion = motion->GetPointer(0);
  in.Frames = static_cast<std::size_t>(frames);
  auto* points = take->GetPoints()
    ? vtkDoubleArray::SafeDownCast(take->GetPoints()->GetData())
    : nullptr;
  auto* orientations =
    vtkDoubleArray::SafeDownCast(take->GetPointData()->GetAbstractArray(arrays::Orientation));
  const vtkIdType samples = frames * joints;
  if (!points || points->GetNumberOfComponents() != 3 || points->GetNumberOfTuples() != samples ||
    !points->HasStandardMemoryLayout() || !orientations ||
    orientations->GetNumberOfComponents() != 4 || orientations->GetNumberOfTuples() != samples ||
    !orientations->HasStandardMemoryLayout())
  {
    error = "the take's points (3 doubles) or Orientation (4 doubles) are not frames x joints";
    return false;
  }
  in.Points = points->GetPointer(0);
  in.Orientations = orientations->GetPointer(0);
  return true;
}

// The scale the BVH reader applied: FileUnits to Units, 1 when they are the same.
bool ReaderScale(vtkPolyData* take, double& scale)
{
  const std::string from = vtkMocapTake::GetFieldString(take->GetFieldData(), "BVH:FileUnits");
  const std::string to = vtkMocapTake::GetUnits(take);
  if (from.empty() || from == to)
  {
    scale = 1.0;
    return true;
  }
  const double a = vtkMocapTake::MillimetresPerUnit(from);
  const double b = vtkMocapTake::MillimetresPerUnit(to);
  if (a == 0.0 || b == 0.0)
  {
    return false;
  }
  scale = a / b; // as vtkMocapBVHReader computes it
  return true;
}
} // namespace

bool IsBVHForwardKinematics(vtkPolyData* take, bvh::SinCos sinCos, int threads, double& scale)
{
  Inputs in;
  std::string error;
  if (!Gather(take, in, error) || !ReaderScale(take, scale))
  {
    return false;
  }
  const std::size_t joints = in.Doc.Joints.size();
  // Blocks of about a million samples (56 MB of scratch), however many joints a frame has.
  // (no more than the take has: a database adds thousands of short takes).
  const std::size_t block =
    std::min(in.Frames, std::max<std::size_t>(1, (std::size_t(1) << 20) / joints));
  std::unique_ptr<double[]> points(new double[block * joints * 3]);
  std::unique_ptr<double[]> orientations(new double[block * joints * 4]);
  for (std::size_t first = 0; first < in.Frames; first += block)
  {
    const std::size_t n = std::min(block, in.Frames - first);
    bvh::ForwardKinematics(in.Doc, in.Motion + first * in.Doc.ChannelCount, n, scale,
      points.get(), orientations.get(), threads, sinCos);
    if (std::memcmp(points.get(), in.Points + first * joints * 3, n * joints * 3 * 8) != 0 ||
      std::memcmp(orientations.get(), in.Orientations + first * joints * 4,
        n * joints * 4 * 8) != 0)
    {
      return false;
    }
  }
  return true;
}

bool ComputeBVHForwardKinematics(
  vtkPolyData* take, double scale, bvh::SinCos sinCos, int threads, std::string& error)
{
  Inputs in;
  if (!Gather(take, in, error))
  {
    return false;
  }
  if (!std::isfinite(scale) || scale <= 0.0)
  {
    error = "the length scale " + std::to_string(scale) + " is not a positive number";
    return false;
  }
  bvh::ForwardKinematics(
    in.Doc, in.Motion, in.Frames, scale, in.Points, in.Orientations, threads, sinCos);
  return true;
}
} // namespace hdf5
} // namespace mocap
