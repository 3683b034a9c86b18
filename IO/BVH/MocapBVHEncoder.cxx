#include "MocapBVHEncoder.h"

#include "MocapQuaternion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace mocap
{
namespace bvh
{
namespace
{
constexpr double Degrees = 180.0 / M_PI;

Eigen::Quaterniond AboutAxis(int axis, double degrees)
{
  const double half = degrees * (M_PI / 360.0);
  Eigen::Quaterniond q(std::cos(half), 0.0, 0.0, 0.0);
  q.coeffs()[axis] = std::sin(half); // coeffs() is x, y, z, w
  return q;
}

// The angle of the rotation a^-1 b, in radians.
double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

double Unwrapped(double degrees, double reference)
{
  return degrees + 360.0 * std::round((reference - degrees) / 360.0);
}

// Angles (degrees) for rotation channels about `axes` (1 to 3 of them) that compose to `q`,
// nearest `reference` (may be null). `residual` gets the rotation left unexpressed.
void SolveAngles(const Eigen::Quaterniond& q, const std::vector<int>& axes, const double* reference,
                 double* angles, double& residual)
{
  const std::size_t n = axes.size();
  std::vector<int> full = axes;
  if (n == 1)
  {
    // The twist about the axis: the closest single-axis rotation.
    const int a = axes[0];
    const double angle = 2.0 * std::atan2(q.coeffs()[a], q.w()) * Degrees;
    angles[0] = reference ? Unwrapped(angle, reference[0]) : angle;
    residual = AngleBetween(AboutAxis(a, angles[0]), q);
    return;
  }
  if (n == 2)
  {
    full.push_back(3 - axes[0] - axes[1]); // the missing axis, solved and dropped
  }
  const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(full[0], full[1], full[2]) * Degrees;
  // Two solutions: Eigen's, and the one through the other branch of the middle angle.
  const bool proper = full[0] == full[2];
  std::array<Eigen::Vector3d, 2> candidates = {
    e, Eigen::Vector3d(e[0] + 180.0, proper ? -e[1] : 180.0 - e[1], e[2] + 180.0)
  };
  double best = 1e300;
  Eigen::Vector3d chosen = e;
  for (Eigen::Vector3d c : candidates)
  {
    const Eigen::Quaterniond r =
      AboutAxis(full[0], c[0]) * AboutAxis(full[1], c[1]) * AboutAxis(full[2], c[2]);
    if (AngleBetween(r, q) > 1e-6)
    {
      continue; // not a solution (the branch formula does not apply to this order)
    }
    double cost = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      if (reference && static_cast<std::size_t>(k) < n)
      {
        c[k] = Unwrapped(c[k], reference[k]);
        cost += std::fabs(c[k] - reference[k]);
      }
      else
      {
        c[k] = Unwrapped(c[k], 0.0);
        cost += std::fabs(c[k]);
      }
    }
    if (cost < best)
    {
      best = cost;
      chosen = c;
    }
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    angles[k] = chosen[k];
  }
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (std::size_t k = 0; k < n; ++k)
  {
    r = r * AboutAxis(axes[k], angles[k]);
  }
  residual = AngleBetween(r, q);
}
} // namespace

Eigen::Quaterniond ChannelRotation(const std::vector<Channel>& channels, const double* values)
{
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (std::size_t c = 0; c < channels.size(); ++c)
  {
    if (IsRotation(channels[c]))
    {
      r = r * AboutAxis(ChannelAxis(channels[c]), values[c]);
    }
  }
  return r;
}

bool EncodeMotion(const Document& doc, const EncodeInput& input, double* motion,
                  EncodeReport& report, std::string& error)
{
  const std::size_t J = doc.Joints.size();
  const std::size_t C = static_cast<std::size_t>(doc.ChannelCount);
  for (const Joint& joint : doc.Joints)
  {
    const auto rotations = std::count_if(joint.Channels.begin(), joint.Channels.end(), IsRotation);
    if (rotations > 3)
    {
      error = "joint " + joint.Name + " has " + std::to_string(rotations) +
        " rotation channels; at most 3 can be written";
      return false;
    }
  }
  std::vector<double> values;
  for (std::size_t f = 0; f < input.Frames; ++f)
  {
    double* row = motion + f * C;
    const double* hint = input.Hints ? input.Hints + f * C : nullptr;
    const double* previous = f > 0 ? motion + (f - 1) * C : nullptr;
    for (std::size_t j = 0; j < J; ++j)
    {
      const Joint& joint = doc.Joints[j];
      const std::size_t n = joint.Channels.size();
      if (n == 0)
      {
        continue;
      }
      double* out = row + joint.FirstChannel;
      const std::size_t sample = f * J + j;
      const int p = joint.Parent;
      const bool missing = (input.Valid &&
                            (input.Valid[sample] == 0 ||
                             (p >= 0 && input.Valid[f * J + static_cast<std::size_t>(p)] == 0)));
      const Eigen::Quaterniond qj = QuaternionFromWXYZ(input.Orientations + 4 * sample);
      const Eigen::Vector3d pj(input.Positions + 3 * sample);
      Eigen::Quaterniond qp = Eigen::Quaterniond::Identity();
      Eigen::Vector3d pp = Eigen::Vector3d::Zero();
      if (p >= 0)
      {
        const std::size_t ps = f * J + static_cast<std::size_t>(p);
        qp = QuaternionFromWXYZ(input.Orientations + 4 * ps);
        pp = Eigen::Vector3d(input.Positions + 3 * ps);
      }
      const Eigen::Quaterniond local = (qp.conjugate() * qj).normalized();
      const Eigen::Vector3d translation = qp.conjugate() * (pj - pp);
      if (missing || !local.coeffs().allFinite() || !translation.allFinite())
      {
        for (std::size_t c = 0; c < n; ++c)
        {
          out[c] = previous ? previous[joint.FirstChannel + c] : 0.0;
        }
        ++report.HeldSamples;
        continue;
      }
      // The original row, where it still gives this pose.
      if (hint)
      {
        const double* h = hint + joint.FirstChannel;
        bool same = AngleBetween(ChannelRotation(joint.Channels, h), local) < 1e-8;
        for (std::size_t c = 0; c < n && same; ++c)
        {
          if (!IsRotation(joint.Channels[c]))
          {
            const double v = translation[ChannelAxis(joint.Channels[c])];
            same = std::fabs(v - h[c]) <= 1e-9 * std::max(1.0, std::fabs(v));
          }
        }
        if (same && std::all_of(h, h + n, [](double v) { return std::isfinite(v); }))
        {
          std::copy_n(h, n, out);
          ++report.HintedJoints;
          continue;
        }
      }
      // Solve: positions directly, rotations as Euler angles of the listed order.
      std::vector<int> axes;
      std::vector<std::size_t> slots;
      for (std::size_t c = 0; c < n; ++c)
      {
        const Channel ch = joint.Channels[c];
        if (IsRotation(ch))
        {
          axes.push_back(ChannelAxis(ch));
          slots.push_back(c);
        }
        else
        {
          // The reader's rule (MocapBVHKinematics): a position channel holds the joint's whole
          // local translation on its axis, replacing OFFSET there.
          out[c] = translation[ChannelAxis(ch)];
        }
      }
      if (!axes.empty())
      {
        double reference[3] = { 0, 0, 0 };
        const double* ref = nullptr;
        const double* source = hint ? hint : previous;
        if (source)
        {
          for (std::size_t k = 0; k < axes.size(); ++k)
          {
            reference[k] = source[joint.FirstChannel + slots[k]];
          }
          ref = reference;
        }
        double angles[3] = { 0, 0, 0 };
        double residual = 0.0;
        SolveAngles(local, axes, ref, angles, residual);
        for (std::size_t k = 0; k < axes.size(); ++k)
        {
          out[slots[k]] = angles[k];
        }
        report.LargestResidual = std::max(report.LargestResidual, residual);
      }
      ++report.SolvedJoints;
    }
  }
  return true;
}

std::string FormatNumber(double value, int decimals)
{
  if (!std::isfinite(value))
  {
    return "0";
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos)
  {
    while (!s.empty() && s.back() == '0')
    {
      s.pop_back();
    }
    if (!s.empty() && s.back() == '.')
    {
      s.pop_back();
    }
  }
  if (s == "-0" || s.empty())
  {
    s = "0";
  }
  return s;
}

namespace
{
void WriteJoint(std::ostream& out, const Document& doc, const std::vector<std::vector<int>>& kids,
                int j, int depth, int decimals)
{
  const Joint& joint = doc.Joints[j];
  const std::string indent(depth, '\t');
  auto offset = [&](const double* o)
  {
    return FormatNumber(o[0], decimals) + " " + FormatNumber(o[1], decimals) + " " +
      FormatNumber(o[2], decimals);
  };
  if (joint.EndSite)
  {
    out << indent << "End Site\n" << indent << "{\n";
    out << indent << "\tOFFSET " << offset(joint.Offset) << "\n" << indent << "}\n";
    return;
  }
  out << indent << (joint.Parent < 0 ? "ROOT " : "JOINT ") << joint.Name << "\n" << indent << "{\n";
  out << indent << "\tOFFSET " << offset(joint.Offset) << "\n";
  out << indent << "\tCHANNELS " << joint.Channels.size();
  for (Channel c : joint.Channels)
  {
    out << " " << ChannelName(c);
  }
  out << "\n";
  for (int k : kids[j])
  {
    WriteJoint(out, doc, kids, k, depth + 1, decimals);
  }
  out << indent << "}\n";
}
} // namespace

void WriteDocument(std::ostream& out, const Document& doc, const double* motion, std::size_t frames,
                   const std::string& frameTime, int decimals)
{
  std::vector<std::vector<int>> kids(doc.Joints.size());
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    if (doc.Joints[j].Parent >= 0)
    {
      kids[doc.Joints[j].Parent].push_back(static_cast<int>(j));
    }
  }
  out << "HIERARCHY\n";
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    if (doc.Joints[j].Parent < 0)
    {
      WriteJoint(out, doc, kids, static_cast<int>(j), 0, decimals);
    }
  }
  out << "MOTION\nFrames: " << frames << "\nFrame Time: " << frameTime << "\n";
  const std::size_t C = static_cast<std::size_t>(doc.ChannelCount);
  std::string line;
  for (std::size_t f = 0; f < frames; ++f)
  {
    line.clear();
    for (std::size_t c = 0; c < C; ++c)
    {
      if (c)
      {
        line += ' ';
      }
      line += FormatNumber(motion[f * C + c], decimals);
    }
    line += '\n';
    out << line;
  }
}
} // namespace bvh
} // namespace mocap
