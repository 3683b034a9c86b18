// libFuzzer target for the BVH parser and kinematics kernels: any bytes must give either a
// document or an error, never a crash, a hang or an allocation beyond the input's size.
#include "MocapBVHKinematics.h"
#include "MocapBVHParser.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const char* text = reinterpret_cast<const char*>(data);
  // The header-only parse (what UpdateInformation reads) first: it must agree with the full
  // parse on the skeleton whenever both succeed, and succeed whenever the full parse does.
  mocap::bvh::Document header;
  std::string headerError;
  const bool headerParsed = mocap::bvh::ParseHeader(text, size, header, headerError);
  mocap::bvh::Document doc;
  std::string error;
  if (!mocap::bvh::ParseStructure(text, size, doc, error))
  {
    return 0;
  }
  if (!headerParsed || header.Joints.size() != doc.Joints.size() ||
    header.ChannelCount != doc.ChannelCount)
  {
    std::abort();
  }
  // Rows are indexed from the bytes, so this is bounded by the input size.
  std::vector<double> motion(doc.Frames() * doc.ChannelCount);
  if (!mocap::bvh::ParseMotion(text, size, doc, motion.data(), 2, error))
  {
    return 0;
  }
  std::vector<double> positions(doc.Frames() * doc.Joints.size() * 3);
  std::vector<double> orientations(doc.Frames() * doc.Joints.size() * 4);
  mocap::bvh::ForwardKinematics(
    doc, motion.data(), doc.Frames(), 1.0, positions.data(), orientations.data(), 1);
  return 0;
}
