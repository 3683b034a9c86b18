// The BVH encoder kernel: a hierarchy (mocap::bvh::Document, as the parser makes) and global
// joint positions and orientations in, the motion channels and the file's text out. The
// inverse of MocapBVHKinematics: a joint's local rotation is parent^-1 * global, split into its
// rotation channels in the order they are listed (Euler angles of that order, on the branch
// nearest the reference: the original row where it still reproduces the pose, else the frame
// before); position channels are the local translation itself (it replaces OFFSET on
// their axes, as the reader has it). VTK-free.
#ifndef MocapBVHEncoder_h
#define MocapBVHEncoder_h

#include "MocapBVHParser.h"
#include "MocapVTKIOBVHModule.h" // for export macro

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>

namespace mocap
{
namespace bvh
{
struct EncodeInput
{
  /// frames x joints x 3, in the units the file is written in (OFFSETs are in these too).
  const double* Positions = nullptr;
  /// frames x joints x 4, quaternions w, x, y, z.
  const double* Orientations = nullptr;
  /// frames x joints, 0 for a missing sample (may be null: all present).
  const std::uint8_t* Valid = nullptr;
  std::size_t Frames = 0;
  /// frames x ChannelCount: the rows the take was read from (may be null). A row's values are
  /// written unchanged for each joint whose pose they still reproduce.
  const double* Hints = nullptr;
};

struct EncodeReport
{
  std::size_t HintedJoints = 0; ///< joint-frames written from the original row
  std::size_t SolvedJoints = 0; ///< joint-frames solved from the pose
  std::size_t HeldSamples = 0;  ///< missing joint-frames written as the frame before
  double LargestResidual = 0.0; ///< radians: rotation the channels could not express
};

/**
 * Fill `motion` (Frames x doc.ChannelCount, degrees and position units) from `input`. The
 * document's joints correspond one to one to the input's joints. Returns false with `error`
 * for a joint with more than three rotation channels.
 */
MOCAPVTKIOBVH_EXPORT bool EncodeMotion(const Document& doc, const EncodeInput& input,
                                       double* motion, EncodeReport& report, std::string& error);

/// `value` with `decimals` digits after the point, trailing zeros dropped ("-0" is "0").
MOCAPVTKIOBVH_EXPORT std::string FormatNumber(double value, int decimals);

/**
 * Write the whole file: HIERARCHY (tab indentation, End Sites for joints marked EndSite) and
 * MOTION with `frames` rows of `motion`. `frameTime` is written as given.
 */
MOCAPVTKIOBVH_EXPORT void WriteDocument(std::ostream& out, const Document& doc,
                                        const double* motion, std::size_t frames,
                                        const std::string& frameTime, int decimals);

/// The local rotation of `channels` (degrees, in listed order) as a quaternion.
MOCAPVTKIOBVH_EXPORT Eigen::Quaterniond ChannelRotation(const std::vector<Channel>& channels,
                                                        const double* values);
} // namespace bvh
} // namespace mocap

#endif
