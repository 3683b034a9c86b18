#include "MocapSkeletonScene.h"

#include <Eigen/Eigenvalues>

#include <cctype>
#include <cmath>
#include <limits>

namespace mocap
{
namespace scene
{
Eigen::Vector3d UpVector(const std::string& upAxis)
{
  double sign = 1.0;
  std::string axis = upAxis;
  if (!axis.empty() && (axis[0] == '-' || axis[0] == '+'))
  {
    sign = axis[0] == '-' ? -1.0 : 1.0;
    axis = axis.substr(1);
  }
  const char c = axis.empty() ? 'Y' : static_cast<char>(std::toupper(axis[0]));
  if (c == 'X')
  {
    return Eigen::Vector3d(sign, 0, 0);
  }
  if (c == 'Z')
  {
    return Eigen::Vector3d(0, 0, sign);
  }
  return Eigen::Vector3d(0, sign, 0);
}

bool FacingDirection(const double* points, const std::uint8_t* sides, const std::uint8_t* valid,
  int joints, const Eigen::Vector3d& up, Eigen::Vector3d& facing)
{
  Eigen::Vector3d sum[3] = { Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
    Eigen::Vector3d::Zero() };
  int count[3] = { 0, 0, 0 };
  for (int j = 0; j < joints; ++j)
  {
    const Eigen::Vector3d p(points[3 * j], points[3 * j + 1], points[3 * j + 2]);
    if ((valid && valid[j] == 0) || sides[j] > 2 || !p.allFinite())
    {
      continue;
    }
    sum[sides[j]] += p;
    ++count[sides[j]];
  }
  if (count[1] == 0 || count[2] == 0)
  {
    return false;
  }
  Eigen::Vector3d left = sum[1] / count[1] - sum[2] / count[2];
  left -= left.dot(up) * up;
  if (left.norm() < 1e-12)
  {
    return false;
  }
  facing = left.normalized().cross(up).normalized();
  return true;
}

bool MainDirection(const double* points, long long n, long long stride,
  const std::uint8_t* present, long long presentStride, const Eigen::Vector3d& up,
  Eigen::Vector3d& direction, double& extent)
{
  // Two orthonormal ground axes.
  Eigen::Vector3d a = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  a = (a - a.dot(up) * up).normalized();
  const Eigen::Vector3d b = up.cross(a);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  long long m = 0;
  for (long long i = 0; i < n; ++i)
  {
    const double* p = points + i * stride;
    if ((present && present[i * presentStride] == 0) || !std::isfinite(p[0] + p[1] + p[2]))
    {
      continue;
    }
    const Eigen::Vector3d v(p[0], p[1], p[2]);
    mean += Eigen::Vector2d(v.dot(a), v.dot(b));
    ++m;
  }
  if (m < 2)
  {
    return false;
  }
  mean /= static_cast<double>(m);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (long long i = 0; i < n; ++i)
  {
    const double* p = points + i * stride;
    if ((present && present[i * presentStride] == 0) || !std::isfinite(p[0] + p[1] + p[2]))
    {
      continue;
    }
    const Eigen::Vector3d v(p[0], p[1], p[2]);
    const Eigen::Vector2d d = Eigen::Vector2d(v.dot(a), v.dot(b)) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov);
  const Eigen::Vector2d axis = solver.eigenvectors().col(1);
  direction = (axis.x() * a + axis.y() * b).normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (long long i = 0; i < n; ++i)
  {
    const double* p = points + i * stride;
    if ((present && present[i * presentStride] == 0) || !std::isfinite(p[0] + p[1] + p[2]))
    {
      continue;
    }
    const double s = Eigen::Vector3d(p[0], p[1], p[2]).dot(direction);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  extent = hi - lo;
  return true;
}

double NiceStep(double span, int divisions)
{
  if (!(span > 0.0) || divisions < 1)
  {
    return 1.0;
  }
  const double raw = span / divisions;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double unit = raw / power;
  return (unit < 1.5 ? 1.0 : (unit < 3.5 ? 2.0 : (unit < 7.5 ? 5.0 : 10.0))) * power;
}

void CameraFrame(int preset, const Eigen::Vector3d& up, const Eigen::Vector3d& facing,
  const Eigen::Vector3d& motion, bool motionMatters, Eigen::Vector3d& toCamera,
  Eigen::Vector3d& viewUp)
{
  const Eigen::Vector3d right = facing.cross(up).normalized();
  viewUp = up;
  switch (preset)
  {
    case Front:
      toCamera = facing;
      break;
    case Side:
      toCamera = right;
      break;
    case Top:
      toCamera = up;
      viewUp = facing;
      break;
    default:
    {
      if (!motionMatters)
      {
        // Standing (a static trial, a T-pose): from the front right, half way between the
        // front and the side, so that arms held out and the legs' sagittal shape both read.
        toCamera = (facing + right).normalized();
        break;
      }
      // Across the motion, from the side the body's right mostly faces (so a walk to the
      // subject's front goes left to right when it is seen from the right).
      Eigen::Vector3d across = motion.cross(up).normalized();
      if (across.dot(right) < 0.0)
      {
        across = -across;
      }
      toCamera = across;
      break;
    }
  }
  if (preset != Top)
  {
    // A little from above (15 degrees), so the ground grid reads as a floor.
    const double elevation = 15.0 * 3.14159265358979323846 / 180.0;
    toCamera = (std::cos(elevation) * toCamera + std::sin(elevation) * up).normalized();
  }
}
} // namespace scene
} // namespace mocap
