// mocap::bvh::ForwardKinematics pinned bit for bit. The points and orientations of a BVH take
// are not stored in a format 1.1+ take file (HDF5Schema.md, "derived arrays"): the reader
// recomputes them with this kernel, so a change that alters a single bit of its output would
// make every such file read back different values. The FNV-1a hashes below are those of the
// kernel's output: SinCos::Portable's as of 2026-12-24, SinCos::Libm's as of 2026-12-15 (main
// f1d3ae2); a change that alters them needs a new `derived` name in the take file, not new
// hashes here.
#include "MocapBVHKinematics.h"
#include "MocapBVHParser.h"
#include "MocapMappedFile.h"
#include "MocapTestSupport.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace
{
std::uint64_t Fnv1a(const std::vector<double>& values)
{
  std::uint64_t hash = 14695981039346656037ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  for (std::size_t i = 0; i < values.size() * sizeof(double); ++i)
  {
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  }
  return hash;
}

struct Kinematics
{
  std::size_t Frames = 0;
  std::size_t Joints = 0;
  std::vector<double> Positions, Orientations;
};

// Parse `path` and run the kernel with `threads` threads and a length scale of `scale`.
Kinematics Compute(const std::string& path, int threads, double scale = 1.0,
                   mocap::bvh::SinCos sinCos = mocap::bvh::SinCos::Portable)
{
  Kinematics k;
  mocap::MappedFile mapped;
  std::string error;
  if (!mapped.Open(path, error))
  {
    ADD_FAILURE() << error;
    return k;
  }
  mocap::bvh::Document doc;
  std::vector<double> motion;
  if (!mocap::bvh::ParseStructure(mapped.Data(), mapped.Size(), doc, error))
  {
    ADD_FAILURE() << path << ": " << error;
    return k;
  }
  k.Frames = doc.Frames();
  k.Joints = doc.Joints.size();
  motion.resize(k.Frames * doc.ChannelCount);
  if (!mocap::bvh::ParseMotion(mapped.Data(), mapped.Size(), doc, motion.data(), 1, error))
  {
    ADD_FAILURE() << path << ": " << error;
    return k;
  }
  k.Positions.resize(k.Frames * k.Joints * 3);
  k.Orientations.resize(k.Frames * k.Joints * 4);
  mocap::bvh::ForwardKinematics(doc, motion.data(), k.Frames, scale, k.Positions.data(),
                                k.Orientations.data(), threads, sinCos);
  return k;
}

void ExpectPinned(const std::string& path, std::uint64_t positions, std::uint64_t orientations,
                  mocap::bvh::SinCos sinCos = mocap::bvh::SinCos::Portable)
{
  for (int threads : { 1, 2, 3 })
  {
    const Kinematics k = Compute(path, threads, 1.0, sinCos);
    EXPECT_EQ(Fnv1a(k.Positions), positions) << path << ", " << threads << " threads";
    EXPECT_EQ(Fnv1a(k.Orientations), orientations) << path << ", " << threads << " threads";
  }
}
} // namespace

TEST(TestMocapBVHKinematics, ProjectTakeIsPinnedBitForBit)
{
  const std::string path = mocap::testing::ProjectDataFile("01_01.bvh");
  const Kinematics k = Compute(path, 1);
  ASSERT_EQ(k.Frames, 2752u);
  ASSERT_EQ(k.Joints, 38u);
  // MANIFEST.md: frame 0's root position is 9.3722 17.8693 -17.3198 (the channels, scale 1).
  EXPECT_DOUBLE_EQ(k.Positions[0], 9.3722);
  EXPECT_DOUBLE_EQ(k.Positions[1], 17.8693);
  EXPECT_DOUBLE_EQ(k.Positions[2], -17.3198);
  ExpectPinned(path, 4108193296985683736ull, 15738361302858371314ull);
}

TEST(TestMocapBVHKinematics, ScaledTakeIsPinnedBitForBit)
{
  const std::string path = mocap::testing::ProjectDataFile("01_01.bvh");
  const Kinematics k = Compute(path, 2, 25.4); // inches to millimetres
  EXPECT_EQ(Fnv1a(k.Positions), 10638114526623839734ull);
  EXPECT_EQ(Fnv1a(k.Orientations), 15738361302858371314ull); // rotations do not scale
}

TEST(TestMocapBVHKinematics, CorpusTakesArePinnedBitForBit)
{
  MOCAP_CORPUS_FILE_OR_SKIP(mocapbank, "bvh-python/test_mocapbank.bvh");
  ExpectPinned(mocapbank, 9448508694730270535ull, 12567039356658218286ull);
  MOCAP_CORPUS_FILE_OR_SKIP(example, "bvhio/example.bvh");
  ExpectPinned(example, 13748159537728871823ull, 15406441158681340807ull);
  MOCAP_CORPUS_FILE_OR_SKIP(simple, "bvh_anim/test_simple.bvh");
  // No rotation of it is other than 0 or 90 degrees about one axis: both arithmetics agree.
  ExpectPinned(simple, 14676964202947086592ull, 8315201295077634389ull);
}

// SinCos::Libm, the arithmetic of every file written before 2026-12-24 (derived name
// "bvh_forward_kinematics"): the hashes of main f1d3ae2. They hold where glibc runs its FMA
// sin and cos (every x86-64 CPU since 2013 and this project's machines); on a CPU without FMA
// glibc's SSE2 versions give other last bits, which is why SinCos::Portable exists (and why
// ctest's TestMocapBVHKinematics.WithoutFMA runs the Portable tests only).
TEST(TestMocapBVHKinematics, LibmArithmeticIsPinnedBitForBit)
{
  const std::string path = mocap::testing::ProjectDataFile("01_01.bvh");
  ExpectPinned(path, 15776841870457125190ull, 3130468551793947657ull, mocap::bvh::SinCos::Libm);
  const Kinematics k = Compute(path, 2, 25.4, mocap::bvh::SinCos::Libm);
  EXPECT_EQ(Fnv1a(k.Positions), 13467206262748732175ull);
  EXPECT_EQ(Fnv1a(k.Orientations), 3130468551793947657ull);
  MOCAP_CORPUS_FILE_OR_SKIP(mocapbank, "bvh-python/test_mocapbank.bvh");
  ExpectPinned(mocapbank, 4427674697119310693ull, 10795044121338757381ull,
               mocap::bvh::SinCos::Libm);
  MOCAP_CORPUS_FILE_OR_SKIP(example, "bvhio/example.bvh");
  ExpectPinned(example, 3383589961665785649ull, 17921809110869496906ull, mocap::bvh::SinCos::Libm);
  MOCAP_CORPUS_FILE_OR_SKIP(simple, "bvh_anim/test_simple.bvh");
  ExpectPinned(simple, 14676964202947086592ull, 8315201295077634389ull, mocap::bvh::SinCos::Libm);
}

// The two arithmetics are the same mathematics: on 01_01 (2752 frames, 38 joints, positions up
// to about 60 units from the origin) they agree to within rounding.
TEST(TestMocapBVHKinematics, PortableAndLibmAgreeToRounding)
{
  const std::string path = mocap::testing::ProjectDataFile("01_01.bvh");
  const Kinematics portable = Compute(path, 2);
  const Kinematics libm = Compute(path, 2, 1.0, mocap::bvh::SinCos::Libm);
  ASSERT_EQ(portable.Positions.size(), libm.Positions.size());
  double largest = 0.0;
  std::size_t different = 0;
  for (std::size_t i = 0; i < portable.Positions.size(); ++i)
  {
    largest = std::max(largest, std::abs(portable.Positions[i] - libm.Positions[i]));
    different += portable.Positions[i] != libm.Positions[i];
  }
  EXPECT_LT(largest, 1e-12);
  EXPECT_GT(different, 0u); // they are two arithmetics: some last bits differ
  largest = 0.0;
  for (std::size_t i = 0; i < portable.Orientations.size(); ++i)
  {
    largest = std::max(largest, std::abs(portable.Orientations[i] - libm.Orientations[i]));
  }
  EXPECT_LT(largest, 1e-15);
}

// HalfAngleCosSin against long double (64-bit mantissa) cosl and sinl of the same half angle:
// within 2 ulp of the result everywhere, on angles as BVH files write them (4 decimals) and on
// arbitrary doubles, small and large; exact at multiples of 180 degrees.
TEST(TestMocapBVHKinematics, HalfAngleCosSinIsWithinTwoUlp)
{
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const long double pi = 3.141592653589793238462643383279502884L;
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i)
  {
    double degrees = 0.0;
    switch (i % 4)
    {
      case 0:
        degrees = std::round(360.0 * uniform(random) * 1e4) / 1e4;
        break;
      case 1:
        degrees = 720.0 * uniform(random);
        break;
      case 2:
        degrees = 1e-6 * uniform(random);
        break;
      default:
        degrees = 1e7 * uniform(random);
        break;
    }
    double c = 0.0, s = 0.0;
    mocap::bvh::HalfAngleCosSin(degrees, c, s);
    // The true values: the half angle reduced exactly to r + 90 q, |r| <= 45, in long double
    // (so that the 64-bit mantissa's error stays relative to the result even where it is
    // small), then the quarter turns applied.
    const long double half = static_cast<long double>(degrees) / 2.0L;
    const long double turns = std::round(half / 90.0L);
    const long double radians = (half - 90.0L * turns) * (pi / 180.0L);
    const long double cosR = std::cos(radians), sinR = std::sin(radians);
    const int quadrant = static_cast<int>(std::fmod(turns, 4.0L) + 4.0L) % 4;
    const long double trueCos = quadrant == 0 ? cosR
      : quadrant == 1                         ? -sinR
      : quadrant == 2                         ? -cosR
                                              : sinR;
    const long double trueSin = quadrant == 0 ? sinR
      : quadrant == 1                         ? cosR
      : quadrant == 2                         ? -sinR
                                              : -cosR;
    auto ulps = [](double value, long double truth)
    {
      const double t = static_cast<double>(truth);
      const double ulp = std::nextafter(std::abs(t), INFINITY) - std::abs(t);
      return static_cast<double>(std::abs(static_cast<long double>(value) - truth) / ulp);
    };
    worst = std::max({ worst, ulps(c, trueCos), ulps(s, trueSin) });
    ASSERT_LE(ulps(c, trueCos), 2.0) << degrees;
    ASSERT_LE(ulps(s, trueSin), 2.0) << degrees;
  }
  RecordProperty("worst_ulp", std::to_string(worst));
  for (double degrees : { 0.0, 180.0, 360.0, -180.0, 540.0, 720.0 })
  {
    double c = 0.0, s = 0.0;
    mocap::bvh::HalfAngleCosSin(degrees, c, s);
    EXPECT_EQ(std::abs(c) + std::abs(s), 1.0) << degrees;
    EXPECT_EQ(std::abs(c) * std::abs(s), 0.0) << degrees;
  }
  double c = 0.0, s = 0.0;
  mocap::bvh::HalfAngleCosSin(-0.0, c, s);
  EXPECT_TRUE(std::signbit(s));
  EXPECT_EQ(c, 1.0);
  mocap::bvh::HalfAngleCosSin(90.0, c, s); // cos 45 = sin 45
  EXPECT_NEAR(c, std::sqrt(0.5), 2.3e-16); // 2 ulp
  EXPECT_NEAR(s, std::sqrt(0.5), 2.3e-16);
}

namespace
{
// The kernel's arithmetic in its plain form, one frame and one joint at a time with Eigen's
// quaternions: what the blocked kernel must reproduce bit for bit.
void ReferenceKinematics(const mocap::bvh::Document& doc, const double* motion, std::size_t frames,
                         double lengthScale, double* positions, double* orientations,
                         mocap::bvh::SinCos sinCos)
{
  const std::size_t joints = doc.Joints.size();
  std::vector<Eigen::Quaterniond> rotation(joints);
  std::vector<Eigen::Vector3d> position(joints);
  for (std::size_t f = 0; f < frames; ++f)
  {
    const double* row = motion + f * static_cast<std::size_t>(doc.ChannelCount);
    for (std::size_t j = 0; j < joints; ++j)
    {
      const mocap::bvh::Joint& joint = doc.Joints[j];
      Eigen::Vector3d move(joint.Offset[0], joint.Offset[1], joint.Offset[2]);
      Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
      for (std::size_t c = 0; c < joint.Channels.size(); ++c)
      {
        const double value = row[joint.FirstChannel + c];
        const int axis = mocap::bvh::ChannelAxis(joint.Channels[c]);
        if (mocap::bvh::IsRotation(joint.Channels[c]))
        {
          double cosine = 0.0, sine = 0.0;
          if (sinCos == mocap::bvh::SinCos::Portable)
          {
            mocap::bvh::HalfAngleCosSin(value, cosine, sine);
          }
          else
          {
            const double half = value * (M_PI / 360.0);
            cosine = std::cos(half);
            sine = std::sin(half);
          }
          Eigen::Quaterniond turn(cosine, 0.0, 0.0, 0.0);
          turn.coeffs()[axis] = sine;
          local = local * turn;
        }
        else
        {
          move[axis] = value;
        }
      }
      move *= lengthScale;
      if (joint.Parent < 0)
      {
        rotation[j] = local;
        position[j] = move;
      }
      else
      {
        rotation[j] = rotation[joint.Parent] * local;
        position[j] = position[joint.Parent] + rotation[joint.Parent] * move;
      }
      Eigen::Map<Eigen::Vector3d>(positions + 3 * (f * joints + j)) = position[j];
      Eigen::Quaterniond q = rotation[j].normalized();
      if (q.w() < 0.0)
      {
        q.coeffs() = -q.coeffs();
      }
      double* o = orientations + 4 * (f * joints + j);
      o[0] = q.w();
      o[1] = q.x();
      o[2] = q.y();
      o[3] = q.z();
    }
  }
}
} // namespace

// Random hierarchies (any channel order, position channels on any joint, repeated axes, End
// Sites, joints without channels) and random motion (signed zeros, large and tiny angles,
// values held for several frames, frame counts that are not a multiple of the kernel's block):
// the kernel on 1 to 3 threads equals the plain formulation in every bit, with either
// arithmetic of the half angles.
TEST(TestMocapBVHKinematics, EqualsThePlainQuaternionArithmeticBitForBit)
{
  std::mt19937_64 random(20261224);
  const mocap::bvh::Channel all[] = {
    mocap::bvh::Channel::Xposition, mocap::bvh::Channel::Yposition, mocap::bvh::Channel::Zposition,
    mocap::bvh::Channel::Xrotation, mocap::bvh::Channel::Yrotation, mocap::bvh::Channel::Zrotation
  };
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial)
  {
    mocap::bvh::Document doc;
    const int joints = 1 + static_cast<int>(random() % 12);
    for (int j = 0; j < joints; ++j)
    {
      mocap::bvh::Joint joint;
      joint.Parent = j == 0 ? -1 : static_cast<int>(random() % j);
      joint.EndSite = j > 0 && random() % 5 == 0;
      for (double& o : joint.Offset)
      {
        o = random() % 4 == 0 ? 0.0 : 30.0 * uniform(random);
      }
      const int channels = joint.EndSite ? 0 : static_cast<int>(random() % 7);
      for (int c = 0; c < channels; ++c)
      {
        joint.Channels.push_back(all[random() % 6]);
      }
      joint.FirstChannel = doc.ChannelCount;
      doc.ChannelCount += channels;
      doc.Joints.push_back(joint);
    }
    const std::size_t frames = 1 + random() % 40;
    std::vector<double> motion(frames * doc.ChannelCount);
    for (std::size_t i = 0; i < motion.size(); ++i)
    {
      const unsigned kind = random() % 8;
      const bool hold = i >= static_cast<std::size_t>(doc.ChannelCount) && kind == 0;
      motion[i] = hold ? motion[i - doc.ChannelCount]
        : kind == 1    ? 0.0
        : kind == 2    ? -0.0
        : kind == 3    ? 720.0 * uniform(random)
        : kind == 4    ? 1e-9 * uniform(random)
        : kind == 5    ? 180.0
                       : 180.0 * uniform(random);
    }
    const double scale = trial % 3 == 0 ? 1.0 : 100.0 * std::abs(uniform(random));
    for (auto sinCos : { mocap::bvh::SinCos::Portable, mocap::bvh::SinCos::Libm })
    {
      std::vector<double> expectedPositions(frames * joints * 3),
        expectedOrientations(frames * joints * 4);
      ReferenceKinematics(doc, motion.data(), frames, scale, expectedPositions.data(),
                          expectedOrientations.data(), sinCos);
      for (int threads : { 1, 2, 3 })
      {
        std::vector<double> positions(expectedPositions.size()),
          orientations(expectedOrientations.size());
        mocap::bvh::ForwardKinematics(doc, motion.data(), frames, scale, positions.data(),
                                      orientations.data(), threads, sinCos);
        ASSERT_EQ(0,
                  std::memcmp(positions.data(), expectedPositions.data(),
                              positions.size() * sizeof(double)))
          << "trial " << trial << ", " << threads << " threads: positions";
        ASSERT_EQ(0,
                  std::memcmp(orientations.data(), expectedOrientations.data(),
                              orientations.size() * sizeof(double)))
          << "trial " << trial << ", " << threads << " threads: orientations";
      }
    }
  }
}
