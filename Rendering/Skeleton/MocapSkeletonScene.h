// Kernels of the skeleton scene: the up vector of a take, the way a body faces, the main
// direction of a motion, a round grid step, and the camera presets. Plain arrays and Eigen.
#ifndef MocapSkeletonScene_h
#define MocapSkeletonScene_h

#include "MocapVTKRenderingSkeletonModule.h" // for export macro

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace mocap
{
namespace scene
{
/// The unit vector of an UpAxis value ("X", "Y", "Z", optionally signed "-Z"); +Y otherwise.
MOCAPVTKRENDERINGSKELETON_EXPORT Eigen::Vector3d UpVector(const std::string& upAxis);

/**
 * The direction a body faces, in the ground plane (unit, perpendicular to `up`): the body's
 * left-pointing vector (mean of the present left joints minus mean of the present right ones,
 * `sides` as mocap::skeleton::Side) crossed with `up`. Returns false when the body has no
 * present joints on one side or the left-right vector is parallel to up.
 */
MOCAPVTKRENDERINGSKELETON_EXPORT bool FacingDirection(const double* points,
  const std::uint8_t* sides, const std::uint8_t* valid, int joints, const Eigen::Vector3d& up,
  Eigen::Vector3d& facing);

/**
 * The main horizontal direction of a path of `n` points (stride 3 doubles between points,
 * points whose `present` is 0 skipped; `present` may be null): the principal axis of the
 * points projected on the ground plane. `extent` receives the path's spread along that axis
 * (the largest minus the smallest projection). Returns false with fewer than two points.
 */
MOCAPVTKRENDERINGSKELETON_EXPORT bool MainDirection(const double* points, long long n,
  long long stride, const std::uint8_t* present, long long presentStride,
  const Eigen::Vector3d& up, Eigen::Vector3d& direction, double& extent);

/// A round step (1, 2 or 5 times a power of ten) near `span / divisions`.
MOCAPVTKRENDERINGSKELETON_EXPORT double NiceStep(double span, int divisions);

/// Camera presets shared by the skeleton and key-pose views.
enum CameraPreset
{
  Auto = 0,  ///< across the main direction of motion (from the front right when it barely
             ///< moves: half way between Front and Side)
  Front = 1, ///< in front of the body, looking at its face
  Side = 2,  ///< on the body's right, looking at its right side
  Top = 3    ///< above, looking down, the body's front at the top of the picture
};

/**
 * The direction from the subject to the camera (unit) and the camera's view-up for a preset,
 * given the body's facing direction and the main direction of motion (both in the ground
 * plane) and whether the motion is large enough to matter. Every preset but Top looks from
 * 15 degrees above the horizon, so the ground grid reads as a floor.
 */
MOCAPVTKRENDERINGSKELETON_EXPORT void CameraFrame(int preset, const Eigen::Vector3d& up,
  const Eigen::Vector3d& facing, const Eigen::Vector3d& motion, bool motionMatters,
  Eigen::Vector3d& toCamera, Eigen::Vector3d& viewUp);
} // namespace scene
} // namespace mocap

#endif
