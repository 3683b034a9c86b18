// mocap::bvh::ForwardKinematics pinned bit for bit. The points and orientations of a BVH take
// are not stored in a format 1.1 take file (HDF5Schema.md, "derived arrays"): the reader
// recomputes them with this kernel, so a change that alters a single bit of its output would
// make every such file read back different values. The FNV-1a hashes below are those of the
// kernel's output as of 2026-12-15 (main f1d3ae2); a change that alters them needs a new
// `derived` name in the take file, not new hashes here.
#include "MocapBVHKinematics.h"
#include "MocapBVHParser.h"
#include "MocapMappedFile.h"
#include "MocapTestSupport.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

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
Kinematics Compute(const std::string& path, int threads, double scale = 1.0)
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
    k.Orientations.data(), threads);
  return k;
}

void ExpectPinned(const std::string& path, std::uint64_t positions, std::uint64_t orientations)
{
  for (int threads : { 1, 2, 3 })
  {
    const Kinematics k = Compute(path, threads);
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
  ExpectPinned(path, 15776841870457125190ull, 3130468551793947657ull);
}

TEST(TestMocapBVHKinematics, ScaledTakeIsPinnedBitForBit)
{
  const std::string path = mocap::testing::ProjectDataFile("01_01.bvh");
  const Kinematics k = Compute(path, 2, 25.4); // inches to millimetres
  EXPECT_EQ(Fnv1a(k.Positions), 13467206262748732175ull);
  EXPECT_EQ(Fnv1a(k.Orientations), 3130468551793947657ull); // rotations do not scale
}

TEST(TestMocapBVHKinematics, CorpusTakesArePinnedBitForBit)
{
  MOCAP_CORPUS_FILE_OR_SKIP(mocapbank, "bvh-python/test_mocapbank.bvh");
  ExpectPinned(mocapbank, 4427674697119310693ull, 10795044121338757381ull);
  MOCAP_CORPUS_FILE_OR_SKIP(example, "bvhio/example.bvh");
  ExpectPinned(example, 3383589961665785649ull, 17921809110869496906ull);
  MOCAP_CORPUS_FILE_OR_SKIP(simple, "bvh_anim/test_simple.bvh");
  ExpectPinned(simple, 14676964202947086592ull, 8315201295077634389ull);
}

namespace
{
// The kernel's arithmetic in its plain form, one frame and one joint at a time with Eigen's
// quaternions: what the blocked kernel must reproduce bit for bit.
void ReferenceKinematics(const mocap::bvh::Document& doc, const double* motion,
  std::size_t frames, double lengthScale, double* positions, double* orientations)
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
          const double half = value * (M_PI / 360.0);
          Eigen::Quaterniond turn(std::cos(half), 0.0, 0.0, 0.0);
          turn.coeffs()[axis] = std::sin(half);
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
// the kernel on 1 to 3 threads equals the plain formulation in every bit.
TEST(TestMocapBVHKinematics, EqualsThePlainQuaternionArithmeticBitForBit)
{
  std::mt19937_64 random(20261224);
  const mocap::bvh::Channel all[] = { mocap::bvh::Channel::Xposition,
    mocap::bvh::Channel::Yposition, mocap::bvh::Channel::Zposition,
    mocap::bvh::Channel::Xrotation, mocap::bvh::Channel::Yrotation,
    mocap::bvh::Channel::Zrotation };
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
        : kind == 1   ? 0.0
        : kind == 2   ? -0.0
        : kind == 3   ? 720.0 * uniform(random)
        : kind == 4   ? 1e-9 * uniform(random)
        : kind == 5   ? 180.0
                      : 180.0 * uniform(random);
    }
    const double scale = trial % 3 == 0 ? 1.0 : 100.0 * std::abs(uniform(random));
    std::vector<double> expectedPositions(frames * joints * 3), expectedOrientations(frames * joints * 4);
    ReferenceKinematics(doc, motion.data(), frames, scale, expectedPositions.data(),
      expectedOrientations.data());
    for (int threads : { 1, 2, 3 })
    {
      std::vector<double> positions(expectedPositions.size()), orientations(expectedOrientations.size());
      mocap::bvh::ForwardKinematics(doc, motion.data(), frames, scale, positions.data(),
        orientations.data(), threads);
      ASSERT_EQ(0, std::memcmp(positions.data(), expectedPositions.data(),
        positions.size() * sizeof(double)))
        << "trial " << trial << ", " << threads << " threads: positions";
      ASSERT_EQ(0, std::memcmp(orientations.data(), expectedOrientations.data(),
        orientations.size() * sizeof(double)))
        << "trial " << trial << ", " << threads << " threads: orientations";
    }
  }
}
