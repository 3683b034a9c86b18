// libFuzzer target for the C3D kernel: parse and decode any bytes, then serialise what was
// parsed and parse that again. Must never crash, read out of bounds, hang or allocate beyond a
// small multiple of the input size. Run: Testing/Fuzzing/run.sh 300 C3D
#include "MocapC3DFile.h"
#include "MocapTextLines.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mocap::c3d::Decoded decoded;
  std::string error;
  if (!mocap::c3d::DecodeBuffer(data, size, decoded, error))
  {
    if (error.empty())
    {
      std::abort(); // a failure must say why
    }
    return 0;
  }
  std::vector<std::string> warnings;
  (void)mocap::c3d::Events(decoded.Model);
  (void)mocap::c3d::PointLabels(decoded.Model, decoded.Shape.Points, warnings);
  (void)mocap::text::UniqueNames(
    mocap::c3d::AnalogLabels(decoded.Model, decoded.Shape.AnalogChannels, warnings));

  // The writer kernel on whatever the parser accepted: the section it writes must parse back
  // to the same records.
  mocap::c3d::File copy = decoded.Model;
  std::vector<std::uint8_t> bytes;
  if (mocap::c3d::SerializeHeaderAndParameters(copy, bytes, error))
  {
    mocap::c3d::File again;
    std::vector<std::string> w;
    if (!mocap::c3d::ParseHeaderAndParameters(bytes.data(), bytes.size(), again, error, w) ||
      again.Records.size() != copy.Records.size())
    {
      std::abort();
    }
  }
  return 0;
}
