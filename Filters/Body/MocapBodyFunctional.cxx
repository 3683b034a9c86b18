// Functional joint centres: SCoRE (Ehrig et al. 2006), the sphere fit and the cluster pose.
#include "MocapBodyFunctional.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace body
{
namespace
{
constexpr int MinimumFrames = 10;

double Degrees(double radians)
{
  return radians * 180.0 / M_PI;
}

// The largest angle (degrees) between a rotation of `q` and their sign-aligned mean.
double RotationRange(const std::vector<Eigen::Quaterniond>& q)
{
  if (q.empty())
  {
    return 0.0;
  }
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const auto& r : q)
  {
    const Eigen::Vector4d c = r.coeffs();
    sum += c.dot(q.front().coeffs()) < 0.0 ? Eigen::Vector4d(-c) : c;
  }
  const Eigen::Vector4d mean = sum.normalized();
  double range = 0.0;
  for (const auto& r : q)
  {
    const double d = std::min(1.0, std::abs(r.coeffs().dot(mean)));
    range = std::max(range, Degrees(2.0 * std::acos(d)));
  }
  return range;
}
} // namespace

bool FitClusterPose(const std::vector<Eigen::Vector3d>& reference,
  const std::vector<Eigen::Vector3d>& current, SegmentPose& pose)
{
  pose.Valid = false;
  const std::size_t n = std::min(reference.size(), current.size());
  Eigen::Vector3d rc = Eigen::Vector3d::Zero(), cc = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (current[i].allFinite() && reference[i].allFinite())
    {
      rc += reference[i];
      cc += current[i];
      ++count;
    }
  }
  if (count < 3)
  {
    return false;
  }
  rc /= count;
  cc /= count;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (current[i].allFinite() && reference[i].allFinite())
    {
      h += (reference[i] - rc) * (current[i] - cc).transpose();
      spread += (reference[i] - rc) * (reference[i] - rc).transpose();
    }
  }
  // Collinear markers leave the rotation about their line undetermined.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> shape(spread);
  if (!(shape.eigenvalues()(1) > 1e-6 * shape.eigenvalues()(2)))
  {
    return false;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  pose.R = v * d * u.transpose();
  pose.T = cc - pose.R * rc;
  pose.Valid = pose.R.allFinite() && pose.T.allFinite();
  return pose.Valid;
}

bool FitSCoRE(const std::vector<SegmentPose>& proximal, const std::vector<SegmentPose>& distal,
  const Eigen::Vector3d& prior1, const Eigen::Vector3d& prior2, FunctionalFit& fit)
{
  fit = FunctionalFit();
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  Matrix6d normal = Matrix6d::Zero();
  Vector6d rhs = Vector6d::Zero();
  std::vector<Eigen::Quaterniond> relative;
  const std::size_t n = std::min(proximal.size(), distal.size());
  for (std::size_t f = 0; f < n; ++f)
  {
    const SegmentPose& a = proximal[f];
    const SegmentPose& b = distal[f];
    if (!a.Valid || !b.Valid)
    {
      continue;
    }
    // Rows [R1  -R2] (c1; c2) = T2 - T1.
    Eigen::Matrix<double, 3, 6> row;
    row.leftCols<3>() = a.R;
    row.rightCols<3>() = -b.R;
    normal += row.transpose() * row;
    rhs += row.transpose() * (b.T - a.T);
    relative.emplace_back(a.R.transpose() * b.R);
  }
  fit.Frames = static_cast<int>(relative.size());
  if (fit.Frames < MinimumFrames)
  {
    return false;
  }
  // Solve in the eigenbasis; a direction whose eigenvalue is small next to the largest (the axis
  // of a hinge, along which the two points slide together) keeps the prior's component. The
  // ratio is about the mean square of the rotation across that direction (1 - cos): 5e-3 is some
  // 6 degrees rms. A walk's hip and knee leave their flexion axis at 0.8e-3 to 2.4e-3 (the
  // c3d.org cluster takes, walking2.c3d): solved, that component follows the soft tissue's
  // noise by 100 mm and more (Documentation/BodyModel.md).
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(normal);
  const Vector6d lambda = eig.eigenvalues();
  const Matrix6d v = eig.eigenvectors();
  Vector6d x0;
  x0 << prior1, prior2;
  Vector6d x = x0;
  const Vector6d g = rhs - normal * x0;
  const double largest = lambda(5);
  if (!(largest > 0.0))
  {
    return false;
  }
  int undetermined = -1;
  for (int i = 0; i < 6; ++i)
  {
    if (lambda(i) > 5e-3 * largest)
    {
      x += v.col(i) * (v.col(i).dot(g) / lambda(i));
    }
    else
    {
      ++fit.Hinge;
      undetermined = i;
    }
  }
  fit.Proximal = x.head<3>();
  fit.Distal = x.tail<3>();
  if (fit.Hinge == 1 && v.col(undetermined).head<3>().norm() > 1e-6)
  {
    const double norm = v.col(undetermined).head<3>().norm();
    fit.AxisProximal = v.col(undetermined).head<3>() / norm;
    fit.AxisDistal = v.col(undetermined).tail<3>() / norm;
  }
  fit.Rms = SCoRERms(proximal, distal, fit.Proximal, fit.Distal);
  fit.Range = RotationRange(relative);
  fit.Radius = std::max(fit.Proximal.norm(), fit.Distal.norm());
  fit.Hinge = std::min(fit.Hinge, 1);
  return fit.Proximal.allFinite() && fit.Distal.allFinite();
}

double SCoRERms(const std::vector<SegmentPose>& proximalPoses,
  const std::vector<SegmentPose>& distalPoses, const Eigen::Vector3d& proximal,
  const Eigen::Vector3d& distal)
{
  double sum = 0.0;
  int frames = 0;
  const std::size_t n = std::min(proximalPoses.size(), distalPoses.size());
  for (std::size_t f = 0; f < n; ++f)
  {
    const SegmentPose& a = proximalPoses[f];
    const SegmentPose& b = distalPoses[f];
    if (a.Valid && b.Valid)
    {
      sum += (a.R * proximal + a.T - b.R * distal - b.T).squaredNorm();
      ++frames;
    }
  }
  return frames > 0 ? std::sqrt(sum / frames) : std::nan("");
}

double HaraHipLateral(double legLengthMm)
{
  return 8.0 + 0.086 * legLengthMm;
}

double LegLengthFromSegments(double femurMm, double shankMm)
{
  return (femurMm + shankMm + 9.0) / (1.0 - 0.078);
}

bool PlaceHingedHips(FunctionalFit& right, FunctionalFit& left,
  const Eigen::Vector3d& midpoint, double halfWidth, std::string& why)
{
  if (right.AxisProximal.isZero() || left.AxisProximal.isZero())
  {
    why = "a hip is not a hinge with one undetermined axis";
    return false;
  }
  // Both axes pointing from the left hip's side to the right hip's.
  const Eigen::Vector3d across = right.Proximal - left.Proximal;
  const double sr = right.AxisProximal.dot(across) < 0.0 ? -1.0 : 1.0;
  const double sl = left.AxisProximal.dot(across) < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d ar = sr * right.AxisProximal, al = sl * left.AxisProximal;
  // The mid-plane's normal: the mean of the two axes. Mirror images of each other about that
  // plane (a walk's hip axes tilt down and back laterally, 17 to 20 degrees on each side in the
  // c3d.org cluster takes), they meet it at the same angle.
  const Eigen::Vector3d u = (ar + al).normalized();
  if (!(ar.dot(u) > std::cos(45.0 * M_PI / 180.0)))
  {
    why = "the two hips' axes are more than 90 deg apart";
    return false;
  }
  // (c + d a - midpoint) . u = +-halfWidth, for each hip.
  const double dr = (halfWidth - (right.Proximal - midpoint).dot(u)) / ar.dot(u);
  const double dl = (-halfWidth - (left.Proximal - midpoint).dot(u)) / al.dot(u);
  right.Proximal += dr * ar;
  right.Distal += dr * sr * right.AxisDistal;
  left.Proximal += dl * al;
  left.Distal += dl * sl * left.AxisDistal;
  return true;
}

bool FitSphere(const std::vector<Eigen::Vector3d>& points, FunctionalFit& fit)
{
  fit = FunctionalFit();
  std::vector<Eigen::Vector3d> p;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : points)
  {
    if (q.allFinite())
    {
      p.push_back(q);
      mean += q;
    }
  }
  fit.Frames = static_cast<int>(p.size());
  if (fit.Frames < MinimumFrames)
  {
    return false;
  }
  mean /= fit.Frames;
  // Algebraic fit about the mean: |q|^2 = 2 q.c + k, q = p - mean.
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (const auto& q0 : p)
  {
    const Eigen::Vector3d q = q0 - mean;
    const Eigen::Vector4d row(2.0 * q.x(), 2.0 * q.y(), 2.0 * q.z(), 1.0);
    normal += row * row.transpose();
    rhs += row * q.squaredNorm();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(normal);
  if (!(eig.eigenvalues()(0) > 1e-12 * eig.eigenvalues()(3)))
  {
    return false; // coplanar or collinear points: no sphere
  }
  const Eigen::Vector4d s = normal.ldlt().solve(rhs);
  Eigen::Vector3d c = s.head<3>();
  double radius = std::sqrt(std::max(0.0, s(3) + c.squaredNorm()));
  // Gauss-Newton on the geometric residuals |q - c| - radius.
  for (int iteration = 0; iteration < 20; ++iteration)
  {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    for (const auto& q0 : p)
    {
      const Eigen::Vector3d d = q0 - mean - c;
      const double len = d.norm();
      if (!(len > 0.0))
      {
        continue;
      }
      const Eigen::Vector4d j(-d.x() / len, -d.y() / len, -d.z() / len, -1.0);
      jtj += j * j.transpose();
      jtr += j * (len - radius);
    }
    const Eigen::Vector4d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite())
    {
      break;
    }
    c += step.head<3>();
    radius += step(3);
    if (step.norm() < 1e-12 * (1.0 + radius))
    {
      break;
    }
  }
  double sum = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  for (const auto& q0 : p)
  {
    const Eigen::Vector3d d = q0 - mean - c;
    sum += (d.norm() - radius) * (d.norm() - radius);
    direction += d.normalized();
  }
  direction.normalize();
  for (const auto& q0 : p)
  {
    const double cosine = std::min(1.0, (q0 - mean - c).normalized().dot(direction));
    fit.Range = std::max(fit.Range, Degrees(std::acos(cosine)));
  }
  fit.Proximal = c + mean;
  fit.Radius = std::abs(radius);
  fit.Rms = std::sqrt(sum / fit.Frames);
  return fit.Proximal.allFinite() && std::isfinite(fit.Radius);
}
} // namespace body
} // namespace mocap
