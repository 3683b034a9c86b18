// The TRC kernel: the text of a Track Row Column marker file in, a table of frames x markers
// out, and back. It knows nothing of VTK's pipeline; vtkMocapTRCReader and vtkMocapTRCWriter
// adapt it. Every count it allocates from comes from what is really in the buffer, never from
// the header's NumFrames / NumMarkers (those are compared with the rows and warned about).
// Documentation/TRC.md describes the variants it accepts.
#ifndef MocapTRCFormat_h
#define MocapTRCFormat_h

#include "MocapTextLines.h"     // for NumberKind
#include "MocapVTKIOTRCModule.h" // for export macro

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mocap
{
namespace trc
{
/// One key/value pair of the header (lines 2 and 3), as written.
struct HeaderField
{
  std::string Key;
  std::string Value;
};

struct Table
{
  /// The fields of line 1 after "PathFileType", as written (e.g. "4", "(X/Y/Z)", "walk.trc").
  std::vector<std::string> PathFileType;
  /// Lines 2 and 3 in file order.
  std::vector<HeaderField> Header;
  double DataRate = 0.0;   // frames per second of the rows
  double CameraRate = 0.0; // 0 when the header has none
  std::string Units;       // "mm", "m", ... as written
  std::vector<std::string> MarkerNames;
  std::vector<double> FrameNumbers; // F: the Frame# column
  std::vector<double> Times;        // F: the Time column (s)
  std::vector<double> Coordinates;  // F*M*3, frame-major, NaN where missing
  std::vector<std::uint8_t> Valid;  // F*M: 1 measured, 0 missing
  /// Samples (f*M + m) that the file left blank rather than writing NaN: kept so that a
  /// writer can reproduce the file.
  std::vector<std::int64_t> BlankSamples;
  bool CRLF = false; // the file's first line ended with CR LF

  std::size_t Frames() const { return this->Times.size(); }
  std::size_t Markers() const { return this->MarkerNames.size(); }
  /// The header value of `key` (case-insensitive), or "" when there is none.
  std::string HeaderValue(const std::string& key) const;
};

/// What kind of text a field holds (mocap::text::NumberKind: Value, Blank, NaN, Infinite,
/// Bad).
using NumberKind = text::NumberKind;

/**
 * Classify `text` (length `size`) and, for Value, set `value`. Accepts a leading '+' and
 * E-notation; surrounding spaces and CR are ignored. Locale-independent. This is
 * mocap::text::ParseNumber reading MSVC's spellings too ("1.#QNAN", "-1.#IND", "1.#INF").
 */
MOCAPVTKIOTRC_EXPORT NumberKind ParseNumber(const char* text, std::size_t size, double& value);

/**
 * Parse a TRC file held in `data`. On failure returns false, sets `error` to a sentence that
 * names the line (1-based) and the problem, and leaves `table` empty. Recoverable oddities
 * (counts that disagree with the rows, short rows, times off the DataRate grid) are appended
 * to `warnings`. `progress`, when set, is called with values in [0, 1].
 */
MOCAPVTKIOTRC_EXPORT bool Parse(const char* data, std::size_t size, Table& table,
  std::string& error, std::vector<std::string>& warnings,
  const std::function<void(double)>& progress = nullptr);

/// What the header lines and the first data row of a TRC file say (see ParseHeader).
struct HeaderSummary
{
  double DeclaredFrames = -1.0; // NumFrames, or -1 when the header has no count
  double DataRate = 0.0;        // DataRate (or CameraRate); 0 when the header gives none
  double FirstTime = 0.0;       // the Time of the first data row
  bool HasRows = false;         // there is a first data row
};

/**
 * Parse lines 1 to 5 and the first data row only: `table` gets the header, the marker names
 * and that one row; `summary` what the header claims. Fails as Parse does on a bad header.
 * For publishing a take's shape without reading its rows.
 */
MOCAPVTKIOTRC_EXPORT bool ParseHeader(const char* data, std::size_t size, Table& table,
  HeaderSummary& summary, std::string& error, std::vector<std::string>& warnings);

/**
 * The text of a TRC file for `table` (LF line ends, or CR LF when table.CRLF). Header values
 * as written are reused where they agree with the table; numbers are written in the shortest
 * form that reads back to the same double; missing samples as NaN, or as blank fields where
 * BlankSamples says the original file had blanks. Returns "" and sets `error` when the table
 * is inconsistent (sizes that do not match).
 */
MOCAPVTKIOTRC_EXPORT std::string Format(const Table& table, const std::string& fileName,
  std::string& error);

/// The shortest decimal text that reads back as exactly `value` ("NaN" for NaN).
MOCAPVTKIOTRC_EXPORT std::string FormatNumber(double value);
} // namespace trc
} // namespace mocap

#endif
