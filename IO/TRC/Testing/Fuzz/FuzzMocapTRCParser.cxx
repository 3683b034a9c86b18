// libFuzzer target for the TRC kernel: any bytes must parse or fail cleanly, and whatever
// parses must format and parse back to the same table.
#include "MocapTRCFormat.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // The header-only parse (what UpdateInformation reads): it must succeed whenever the full
  // parse does, and name the same markers.
  mocap::trc::Table header;
  mocap::trc::HeaderSummary summary;
  std::string headerError;
  std::vector<std::string> headerWarnings;
  const bool headerParsed = mocap::trc::ParseHeader(
    reinterpret_cast<const char*>(data), size, header, summary, headerError, headerWarnings);
  mocap::trc::Table table;
  std::string error;
  std::vector<std::string> warnings;
  if (!mocap::trc::Parse(reinterpret_cast<const char*>(data), size, table, error, warnings))
  {
    if (error.empty())
    {
      std::abort(); // a failure must say why
    }
    return 0;
  }
  if (!headerParsed || header.Markers() != table.Markers())
  {
    std::abort();
  }
  if (table.Coordinates.size() != table.Frames() * table.Markers() * 3 ||
    table.Valid.size() != table.Frames() * table.Markers() || !(table.DataRate > 0.0))
  {
    std::abort();
  }
  const std::string text = mocap::trc::Format(table, "fuzz.trc", error);
  if (text.empty())
  {
    return 0; // e.g. a marker name that a TRC file cannot hold
  }
  mocap::trc::Table again;
  warnings.clear();
  if (!mocap::trc::Parse(text.data(), text.size(), again, error, warnings))
  {
    std::abort(); // what we write we must read
  }
  if (again.Frames() != table.Frames() || again.Markers() != table.Markers())
  {
    std::abort();
  }
  for (std::size_t i = 0; i < table.Coordinates.size(); ++i)
  {
    const double a = table.Coordinates[i], b = again.Coordinates[i];
    if (!(a == b || (std::isnan(a) && std::isnan(b))))
    {
      std::abort();
    }
  }
  return 0;
}
