#include "MocapBVHKinematics.h"

#include "MocapParallel.h"
#include "MocapTargetClones.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace mocap
{
namespace bvh
{
namespace
{
// Frames are computed a block at a time, each arithmetic step for every frame of the block in
// one loop, so that the compiler runs it on vector registers (the joint-by-joint recursion runs
// across joints, never across frames). A frame's numbers are still those of the one-frame
// quaternion arithmetic this kernel has always had: every operation below is the one Eigen
// 3.4's Quaterniond code performs (its SSE2 product, `_transformVector`, `normalized`), in the
// same order, with no fused multiply-add (CMakeLists.txt compiles this file with
// -ffp-contract=off), so each lane gives those bits exactly. That matters: a format 1.1+ take
// file does not store a BVH take's points and orientations but recomputes them with this
// kernel (HDF5Schema.md), and TestMocapBVHKinematics pins its output bit for bit, against
// hashes and against the plain Eigen formulation.
constexpr std::size_t Lanes = 8;

// FrameRange is compiled for AVX-512F, AVX2 and the baseline (MocapTargetClones.h): AVX2 runs
// the kernel about 1.6 times faster than the baseline and AVX-512 1.15 times faster again, with
// the same bits, since every lane does the same IEEE operations and -ffp-contract=off keeps
// the FMA that AVX-512F brings out. The helpers are inlined into each copy so that they run on
// its registers.
constexpr std::uint64_t SignBit = std::uint64_t(1) << 63;

MOCAP_INLINE_INTO_CLONES std::uint64_t Bits(double value)
{
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

MOCAP_INLINE_INTO_CLONES double FromBits(std::uint64_t bits)
{
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

struct Quaternions
{
  double W[Lanes], X[Lanes], Y[Lanes], Z[Lanes];
};

struct Vectors
{
  double X[Lanes], Y[Lanes], Z[Lanes];
};

MOCAP_INLINE_INTO_CLONES void SetIdentity(Quaternions& q)
{
  for (std::size_t k = 0; k < Lanes; ++k)
  {
    q.W[k] = 1.0;
    q.X[k] = 0.0;
    q.Y[k] = 0.0;
    q.Z[k] = 0.0;
  }
}

// r = a * b, in the order of Eigen's SSE2 quat_product for double (Geometry_SIMD.h):
// xy = (w*b.xy + y*b.zw) -/+ swap(z*b.xy - x*b.zw), zw = (w*b.zw - y*b.xy) +/- swap(z*b.zw +
// x*b.xy). `r` may be `a` or `b`.
MOCAP_INLINE_INTO_CLONES void Multiply(const Quaternions& a, const Quaternions& b, Quaternions& r)
{
  for (std::size_t k = 0; k < Lanes; ++k)
  {
    const double aw = a.W[k], ax = a.X[k], ay = a.Y[k], az = a.Z[k];
    const double bw = b.W[k], bx = b.X[k], by = b.Y[k], bz = b.Z[k];
    const double x = (aw * bx + ay * bz) - (az * by - ax * bw);
    const double y = (aw * by + ay * bw) + (az * bx - ax * bz);
    const double z = (aw * bz - ay * bx) + (az * bw + ax * by);
    const double w = (aw * bw - ay * by) - (az * bz + ax * bx);
    r.W[k] = w;
    r.X[k] = x;
    r.Y[k] = y;
    r.Z[k] = z;
  }
}

// to = from + q * v (Eigen's _transformVector: uv = q.vec x v; uv += uv; v + w*uv + q.vec x uv).
MOCAP_INLINE_INTO_CLONES void MoveBy(const Vectors& from, const Quaternions& q, const Vectors& v,
                                     Vectors& to)
{
  for (std::size_t k = 0; k < Lanes; ++k)
  {
    const double qw = q.W[k], qx = q.X[k], qy = q.Y[k], qz = q.Z[k];
    const double vx = v.X[k], vy = v.Y[k], vz = v.Z[k];
    double ux = qy * vz - qz * vy;
    double uy = qz * vx - qx * vz;
    double uz = qx * vy - qy * vx;
    ux += ux;
    uy += uy;
    uz += uz;
    const double rx = (vx + qw * ux) + (qy * uz - qz * uy);
    const double ry = (vy + qw * uy) + (qz * ux - qx * uz);
    const double rz = (vz + qw * uz) + (qx * uy - qy * ux);
    to.X[k] = from.X[k] + rx;
    to.Y[k] = from.Y[k] + ry;
    to.Z[k] = from.Z[k] + rz;
  }
}

// Writes q normalised (Eigen's normalized(): the squared norm summed as SSE2 pairs, (x² + z²)
// + (y² + w²), each coefficient divided by its square root unless it is 0) with w >= 0, as w,
// x, y, z, for `count` frames of one joint.
MOCAP_INLINE_INTO_CLONES void StoreOrientations(const Quaternions& q, std::size_t count,
                                                std::size_t stride, double* out)
{
  double w[Lanes], x[Lanes], y[Lanes], z[Lanes];
  for (std::size_t k = 0; k < Lanes; ++k)
  {
    // Written as selects, not branches, so that the loop runs on vector registers (x / 1 is
    // x, and negation is flipping the sign bit).
    const double squared =
      (q.X[k] * q.X[k] + q.Z[k] * q.Z[k]) + (q.Y[k] * q.Y[k] + q.W[k] * q.W[k]);
    const double norm = squared > 0.0 ? std::sqrt(squared) : 1.0;
    const double unitW = q.W[k] / norm;
    const std::uint64_t flip = unitW < 0.0 ? SignBit : 0;
    w[k] = FromBits(Bits(unitW) ^ flip);
    x[k] = FromBits(Bits(q.X[k] / norm) ^ flip);
    y[k] = FromBits(Bits(q.Y[k] / norm) ^ flip);
    z[k] = FromBits(Bits(q.Z[k] / norm) ^ flip);
  }
  for (std::size_t k = 0; k < count; ++k)
  {
    double* o = out + k * stride;
    o[0] = w[k];
    o[1] = x[k];
    o[2] = y[k];
    o[3] = z[k];
  }
}

MOCAP_INLINE_INTO_CLONES void StorePositions(const Vectors& p, std::size_t count,
                                             std::size_t stride, double* out)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    double* o = out + k * stride;
    o[0] = p.X[k];
    o[1] = p.Y[k];
    o[2] = p.Z[k];
  }
}

// fdlibm's minimax polynomials for sin and cos on [-pi/4, pi/4] (k_sin.c, k_cos.c; error
// below 1 ulp there).
constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                 S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                 S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                 C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                 C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
// Above this a half angle is first reduced modulo 360 degrees (fmod is exact), so that the
// quarter turns below stay exact integers.
constexpr double LargeHalfAngle = 0x1p40;

double ReduceHalfAngle(double half)
{
  return std::fabs(half) < LargeHalfAngle ? half : std::fmod(half, 360.0);
}

// cos and sin of `half` degrees, |half| < LargeHalfAngle (or NaN), branch-free so that a loop of
// it runs on vector registers. half = r + 90 q with q the nearest integer (the magic-number
// rounding leaves q mod 4 in the low bits of `shifted`) and r = half - 90 q exact (|r| <= 45 +
// a rounding, a multiple of half's ulp no larger than half); then the polynomials of r in
// radians, swapped and negated by quadrant.
MOCAP_INLINE_INTO_CLONES void ReducedCosSin(double half, double& cosine, double& sine)
{
  constexpr double Round = 0x1.8p52;
  const double shifted = half * (1.0 / 90.0) + Round;
  const double turns = shifted - Round;
  const std::uint64_t quadrant = Bits(shifted);
  const double x = (half - 90.0 * turns) * (M_PI / 180.0);
  const double z = x * x;
  const double sinPolynomial =
    x + (z * x) * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const double sinR = std::copysign(sinPolynomial, x); // the same but for sin(-0) = -0
  const double cosR =
    1.0 - (0.5 * z - z * (z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))))));
  // q odd: cos and sin swap; sin < 0 for q = 2, 3 and cos < 0 for q = 1, 2 (mod 4).
  const std::uint64_t swap = std::uint64_t(0) - (quadrant & 1);
  const std::uint64_t c = (Bits(sinR) & swap) | (Bits(cosR) & ~swap);
  const std::uint64_t s = (Bits(cosR) & swap) | (Bits(sinR) & ~swap);
  cosine = FromBits(c ^ (((quadrant + 1) & 2) << 62));
  sine = FromBits(s ^ ((quadrant & 2) << 62));
}

// HalfAngleCosSin for a block of frames.
MOCAP_INLINE_INTO_CLONES void PortableHalfAngles(const double* degrees, double* cosine,
                                                 double* sine)
{
  double half[Lanes];
  bool large = false;
  for (std::size_t k = 0; k < Lanes; ++k)
  {
    half[k] = 0.5 * degrees[k];
    large |= !(std::fabs(half[k]) < LargeHalfAngle);
  }
  if (large)
  {
    for (std::size_t k = 0; k < Lanes; ++k)
    {
      half[k] = ReduceHalfAngle(half[k]);
    }
  }
  for (std::size_t k = 0; k < Lanes; ++k)
  {
    ReducedCosSin(half[k], cosine[k], sine[k]);
  }
}

// SinCos::Libm: the half-angle cosine and sine of every rotation channel value, computed once
// per distinct value: many channels hold still for long stretches (a fifth of 01_01's:
// fingers, toes, the root's unused ones), and a value equal to the previous frame's, bit for
// bit, reuses its numbers (libm's sin and cos are several times the cost of the comparison).
class HalfAngles
{
public:
  explicit HalfAngles(std::size_t channels)
    : Last(channels, 0)
    , Cos(channels, 1.0)
    , Sin(channels, 0.0)
    , Known(channels, 0)
  {
  }

  void Get(std::size_t channel, double degrees, double& c, double& s)
  {
    const std::uint64_t bits = Bits(degrees);
    if (!this->Known[channel] || bits != this->Last[channel])
    {
      const double half = degrees * (M_PI / 360.0);
      this->Cos[channel] = std::cos(half);
      this->Sin[channel] = std::sin(half);
      this->Last[channel] = bits;
      this->Known[channel] = 1;
    }
    c = this->Cos[channel];
    s = this->Sin[channel];
  }

private:
  std::vector<std::uint64_t> Last;
  std::vector<double> Cos, Sin;
  std::vector<unsigned char> Known; // not vector<bool>: a byte each is faster
};

MOCAP_TARGET_CLONES void FrameRange(const Document& doc, const double* motion, std::size_t begin,
                                    std::size_t end, double lengthScale, double* positions,
                                    double* orientations, SinCos sinCos)
{
  const std::size_t joints = doc.Joints.size();
  const std::size_t channels = static_cast<std::size_t>(doc.ChannelCount);
  std::vector<Quaternions> rotation(joints);
  std::vector<Vectors> position(joints);
  Quaternions local, turn;
  Vectors move;
  HalfAngles halves(channels);
  for (std::size_t f0 = begin; f0 < end; f0 += Lanes)
  {
    // A short last block repeats its last frame in the unused lanes (computed, not stored).
    const std::size_t count = std::min(Lanes, end - f0);
    const double* rows[Lanes];
    for (std::size_t k = 0; k < Lanes; ++k)
    {
      rows[k] = motion + (f0 + std::min(k, count - 1)) * channels;
    }
    for (std::size_t j = 0; j < joints; ++j)
    {
      const Joint& joint = doc.Joints[j];
      const std::size_t c0 = static_cast<std::size_t>(joint.FirstChannel);
      for (std::size_t k = 0; k < Lanes; ++k)
      {
        move.X[k] = joint.Offset[0];
        move.Y[k] = joint.Offset[1];
        move.Z[k] = joint.Offset[2];
      }
      SetIdentity(local);
      for (std::size_t c = 0; c < joint.Channels.size(); ++c)
      {
        const Channel channel = joint.Channels[c];
        const int axis = ChannelAxis(channel);
        if (IsRotation(channel))
        {
          for (std::size_t k = 0; k < Lanes; ++k)
          {
            turn.X[k] = turn.Y[k] = turn.Z[k] = 0.0;
          }
          double* sine = axis == 0 ? turn.X : (axis == 1 ? turn.Y : turn.Z);
          if (sinCos == SinCos::Portable)
          {
            double degrees[Lanes];
            for (std::size_t k = 0; k < Lanes; ++k)
            {
              degrees[k] = rows[k][c0 + c];
            }
            PortableHalfAngles(degrees, turn.W, sine);
          }
          else
          {
            for (std::size_t k = 0; k < Lanes; ++k)
            {
              halves.Get(c0 + c, rows[k][c0 + c], turn.W[k], sine[k]);
            }
          }
          Multiply(local, turn, local);
        }
        else
        {
          // A position channel holds the joint's whole local translation on its axis: it
          // replaces OFFSET there (as Blender and bvhio read it), on the root as on any joint.
          double* to = axis == 0 ? move.X : (axis == 1 ? move.Y : move.Z);
          for (std::size_t k = 0; k < Lanes; ++k)
          {
            to[k] = rows[k][c0 + c];
          }
        }
      }
      for (std::size_t k = 0; k < Lanes; ++k)
      {
        move.X[k] *= lengthScale;
        move.Y[k] *= lengthScale;
        move.Z[k] *= lengthScale;
      }
      if (joint.Parent < 0)
      {
        rotation[j] = local;
        position[j] = move;
      }
      else
      {
        const std::size_t parent = static_cast<std::size_t>(joint.Parent);
        Multiply(rotation[parent], local, rotation[j]);
        MoveBy(position[parent], rotation[parent], move, position[j]);
      }
      const std::size_t sample = f0 * joints + j;
      StorePositions(position[j], count, 3 * joints, positions + 3 * sample);
      StoreOrientations(rotation[j], count, 4 * joints, orientations + 4 * sample);
    }
  }
}
} // namespace

void HalfAngleCosSin(double degrees, double& cosine, double& sine)
{
  ReducedCosSin(ReduceHalfAngle(0.5 * degrees), cosine, sine);
}

void ForwardKinematics(const Document& doc, const double* motion, std::size_t frames,
                       double lengthScale, double* positions, double* orientations, int threads,
                       SinCos sinCos)
{
  // Below about a thousand frames a second thread costs more than it saves.
  threads = std::max(1, std::min<int>(threads, static_cast<int>(frames / 1024) + 1));
  ParallelRanges(
    frames, threads,
    [&](int, std::size_t begin, std::size_t end)
    { FrameRange(doc, motion, begin, end, lengthScale, positions, orientations, sinCos); });
}
} // namespace bvh
} // namespace mocap
