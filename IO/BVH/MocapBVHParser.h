// The BVH parser kernel: bytes in, a hierarchy and a frames x channels table of numbers out.
// It knows nothing of VTK's pipeline; vtkMocapBVHReader adapts it. Every count it uses to
// allocate comes from what is really in the buffer, never from the file's own claims.
#ifndef MocapBVHParser_h
#define MocapBVHParser_h

#include "MocapVTKIOBVHModule.h" // for export macro

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mocap
{
namespace bvh
{
enum class Channel : std::uint8_t
{
  Xposition = 0,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

MOCAPVTKIOBVH_EXPORT const char* ChannelName(Channel channel);
inline bool IsRotation(Channel c)
{
  return c >= Channel::Xrotation;
}
/// 0, 1, 2 for X, Y, Z.
inline int ChannelAxis(Channel c)
{
  return static_cast<int>(c) % 3;
}

struct Joint
{
  std::string Name;
  int Parent = -1;
  double Offset[3] = { 0.0, 0.0, 0.0 };
  std::vector<Channel> Channels;
  int FirstChannel = 0; // column of its first channel in a motion row
  bool EndSite = false; // an End Site: no channels, named <parent>_End
};

struct Document
{
  std::vector<Joint> Joints; // depth-first order: a parent precedes its children
  int ChannelCount = 0;
  double FrameTime = 0.0;
  std::string FrameTimeText;      // as written, e.g. ".0083333"
  long long DeclaredFrames = -1;  // the Frames: line
  std::string DeclaredFramesText; // as written, for messages
  std::vector<std::size_t> Rows;  // byte offset of every non-blank motion row
  std::vector<std::size_t> RowLines; // its 1-based line number
  std::vector<std::string> Warnings;

  std::size_t Frames() const { return this->Rows.size(); }
  /// The frame rate 1/FrameTime, snapped to the integer rate R when the written frame time is
  /// 1/R rounded to the digits it was written with (".0083333" is 120 Hz, not 120.0005 Hz).
  double FrameRate() const;
};

struct Limits
{
  int MaxJoints = 100000;
  int MaxNameLength = 1024;
};

/**
 * Parse the HIERARCHY and the MOTION header (`Frames:`, `Frame Time:`) only: Rows stays empty.
 * For publishing a take's shape without reading its motion. Fails as ParseStructure does.
 */
MOCAPVTKIOBVH_EXPORT bool ParseHeader(
  const char* data, std::size_t size, Document& doc, std::string& error, const Limits& limits = {});

/**
 * Parse the HIERARCHY and the MOTION header, and index the motion rows. On failure returns
 * false with `error` = "line N: what is wrong".
 */
MOCAPVTKIOBVH_EXPORT bool ParseStructure(
  const char* data, std::size_t size, Document& doc, std::string& error, const Limits& limits = {});

/**
 * Parse the motion rows into `out` (Frames() x ChannelCount doubles, row-major), using up to
 * `threads` threads. Each row must hold exactly ChannelCount finite numbers. `progress`, if
 * given, is called from the calling thread with values in [0, 1].
 */
MOCAPVTKIOBVH_EXPORT bool ParseMotion(const char* data, std::size_t size, const Document& doc,
  double* out, int threads, std::string& error,
  const std::function<void(double)>& progress = nullptr);
} // namespace bvh
} // namespace mocap

#endif
