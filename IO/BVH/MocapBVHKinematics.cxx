#include "MocapBVHKinematics.h"

#include "MocapParallel.h"
#include "MocapQuaternion.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mocap
{
namespace bvh
{
namespace
{
// Rotations are composed as quaternions: a product costs 16 multiplications against 27 for
// 3x3 matrices, and the stored orientation needs no matrix-to-quaternion conversion.
Eigen::Quaterniond AboutAxis(int axis, double degrees)
{
  const double half = degrees * (M_PI / 360.0);
  Eigen::Quaterniond q(std::cos(half), 0.0, 0.0, 0.0);
  q.coeffs()[axis] = std::sin(half); // coeffs() is x, y, z, w
  return q;
}

void FrameRange(const Document& doc, const double* motion, std::size_t begin, std::size_t end,
                double lengthScale, double* positions, double* orientations)
{
  const std::size_t joints = doc.Joints.size();
  std::vector<Eigen::Quaterniond> rotation(joints);
  std::vector<Eigen::Vector3d> position(joints);
  for (std::size_t f = begin; f < end; ++f)
  {
    const double* row = motion + f * doc.ChannelCount;
    for (std::size_t j = 0; j < joints; ++j)
    {
      const Joint& joint = doc.Joints[j];
      Eigen::Vector3d translation(joint.Offset[0], joint.Offset[1], joint.Offset[2]);
      Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
      for (std::size_t c = 0; c < joint.Channels.size(); ++c)
      {
        const Channel channel = joint.Channels[c];
        const double value = row[joint.FirstChannel + c];
        if (IsRotation(channel))
        {
          local = local * AboutAxis(ChannelAxis(channel), value);
        }
        else
        {
          // A position channel holds the joint's whole local translation on its axis: it
          // replaces OFFSET there (as Blender and bvhio read it), on the root as on any joint.
          translation[ChannelAxis(channel)] = value;
        }
      }
      translation *= lengthScale;
      if (joint.Parent < 0)
      {
        rotation[j] = local;
        position[j] = translation;
      }
      else
      {
        rotation[j] = rotation[joint.Parent] * local;
        position[j] = position[joint.Parent] + rotation[joint.Parent] * translation;
      }
      const std::size_t sample = f * joints + j;
      Eigen::Map<Eigen::Vector3d>(positions + 3 * sample) = position[j];
      Eigen::Quaterniond q = rotation[j].normalized();
      if (q.w() < 0.0)
      {
        q.coeffs() = -q.coeffs(); // one sign convention: w >= 0
      }
      QuaternionToWXYZ(q, orientations + 4 * sample);
    }
  }
}
} // namespace

void ForwardKinematics(const Document& doc, const double* motion, std::size_t frames,
                       double lengthScale, double* positions, double* orientations, int threads)
{
  // Below about a thousand frames a second thread costs more than it saves.
  threads = std::max(1, std::min<int>(threads, static_cast<int>(frames / 1024) + 1));
  ParallelRanges(frames, threads,
                 [&](int, std::size_t begin, std::size_t end)
                 { FrameRange(doc, motion, begin, end, lengthScale, positions, orientations); });
}
} // namespace bvh
} // namespace mocap
