// The C3D file kernel: a faithful model of a C3D file (header, parameter section in file order,
// data-section layout), a bounds-checked parser over a byte buffer, a frame decoder that writes
// into caller-owned contiguous arrays, and a serialiser that writes the model back as Intel
// float. It knows nothing of VTK; vtkMocapC3DReader and vtkMocapC3DWriter adapt it.
//
// Written from the C3D User Guide (c3d.org). Quirks handled: the three processor formats
// (Intel, DEC/VAX, MIPS/SGI), DEC floating point converted exactly, the header's parameter-block
// pointer, POINT:DATA_START preferred over the header, frame counts above 65535 (POINT:FRAMES as
// float, POINT:LONG_FRAMES, TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD), header counts that
// disagree with the parameters or with the file length (read what is there and warn).
#ifndef MocapC3DFile_h
#define MocapC3DFile_h

#include "MocapVTKIOC3DModule.h" // for export macro

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mocap
{
namespace c3d
{
constexpr std::size_t BlockSize = 512;
/// The parameter section ends at most at block 255 + 255 blocks: a reader never needs more of
/// the file than this to parse the header and all parameters.
constexpr std::size_t MaxPrefixBytes = BlockSize * 511;
constexpr int MaxHeaderEvents = 18;

enum class Processor : std::uint8_t
{
  Intel = 84,
  DEC = 85,
  MIPS = 86
};

/// Parameter element types, as stored in the file.
enum ParameterType : int
{
  Char = -1,
  Byte = 1,
  Int16 = 2,
  Float = 4
};

/// The 512-byte header, with multi-byte values converted to host (IEEE, little-endian) values.
struct MOCAPVTKIOC3D_EXPORT Header
{
  std::uint8_t ParameterBlock = 2; ///< 1-based block of the parameter section
  std::uint8_t Key = 0x50;
  std::uint16_t PointCount = 0;
  std::uint16_t AnalogPerFrame = 0; ///< analog channels x samples per frame
  std::uint16_t FirstFrame = 1;     ///< 1-based
  std::uint16_t LastFrame = 0;
  std::uint16_t MaxInterpolationGap = 0;
  float Scale = -1.0f;
  std::uint16_t DataStart = 0; ///< 1-based block of the data section
  std::uint16_t AnalogSamplesPerFrame = 0;
  float FrameRate = 0.0f;
  std::uint16_t LabelRangeKey = 0;
  std::uint16_t LabelRangeBlock = 0;
  std::uint16_t EventKey = 12345; ///< 12345 when event labels have 4 characters
  std::uint16_t EventCount = 0;
  std::array<float, MaxHeaderEvents> EventTimes{};
  std::array<std::uint8_t, MaxHeaderEvents> EventDisplay{};
  std::array<std::string, MaxHeaderEvents> EventLabels{}; ///< raw 4 characters each
};

/// A group or a parameter, as it appears in the parameter section.
struct MOCAPVTKIOC3D_EXPORT Record
{
  bool IsGroup = false;
  int GroupId = 0; ///< positive: the group's id, or the id of the parameter's group
  std::string Name;
  bool Locked = false;
  std::string Description;
  // parameters only
  int Type = Int16;
  std::vector<int> Dimensions;
  /// Element data, converted to host representation (int16 and float native, chars raw).
  std::vector<std::uint8_t> Data;

  /// Number of elements: the product of the dimensions (1 for a scalar).
  std::size_t Count() const;
  /// Element `i` as a number (Byte unsigned, Int16 signed, Float); 0 when out of range/chars.
  double Number(std::size_t i) const;
  /// The elements as strings: one per column of dimension 0 (raw, with padding kept).
  std::vector<std::string> RawStrings() const;
  /// The same, with trailing spaces and NULs removed.
  std::vector<std::string> Strings() const;

  void SetInt16(const std::vector<int>& values);   ///< 1-D (or scalar when one value)
  void SetFloat(const std::vector<float>& values); ///< 1-D (or scalar when one value)
  void SetStrings(const std::vector<std::string>& values, int width); ///< 2-D char array
  void SetString(const std::string& value);                           ///< 1-D char array
};

/// Everything the parser keeps of a file except its data section.
struct MOCAPVTKIOC3D_EXPORT File
{
  Header Head;
  Processor Proc = Processor::Intel;
  std::vector<Record> Records; ///< groups and parameters in file order
  /// Byte offset just past the last parameter record; 0 for a model that was not parsed.
  std::size_t ParameterEnd = 0;

  const Record* FindGroup(const std::string& group) const;
  const Record* Find(const std::string& group, const std::string& name) const;
  Record* Find(const std::string& group, const std::string& name);
  /// The name of group `id`, or "" when the file has no such group.
  std::string GroupName(int id) const;
  /// Find or create (appended) group `group`; returns its id.
  int EnsureGroup(const std::string& group);
  /// Find or create (appended) parameter `group:name`.
  Record& Ensure(const std::string& group, const std::string& name);
  void Remove(const std::string& group, const std::string& name);
  /// Strings of `name`, `name`2, `name`3... of `group` concatenated (e.g. POINT:LABELS2).
  std::vector<std::string> ConcatenatedStrings(const std::string& group,
                                               const std::string& name) const;
  /// First number of a parameter, or `fallback` when it is absent or empty.
  double Number(const std::string& group, const std::string& name, double fallback) const;
};

/// Where and how the data section is laid out, worked out from header, parameters and size.
struct MOCAPVTKIOC3D_EXPORT Layout
{
  bool IsFloat = false;
  std::size_t Points = 0;
  std::size_t Frames = 0;           ///< frames really present (what the reader delivers)
  std::uint64_t DeclaredFrames = 0; ///< frames the file declares
  std::uint32_t FirstFrame = 1;     ///< 1-based
  double PointRate = 0.0;
  double Scale = 1.0; ///< POINT:SCALE (negative for float files)
  std::size_t AnalogChannels = 0;
  std::size_t AnalogSamplesPerFrame = 0;
  double AnalogRate = 0.0;
  bool AnalogUnsigned = false;
  std::vector<double> AnalogScale;  ///< per channel, SCALE * GEN_SCALE
  std::vector<double> AnalogOffset; ///< per channel
  std::uint64_t DataOffset = 0;     ///< byte offset of the data section
  std::size_t FrameBytes = 0;

  std::size_t AnalogSamples() const { return this->Frames * this->AnalogSamplesPerFrame; }
};

/// An event, from the EVENT group or from the header.
struct MOCAPVTKIOC3D_EXPORT Event
{
  std::string Label;
  std::string Context;
  std::string Description;
  double Time = 0.0; ///< seconds
};

/// Parse header and parameter section from the first bytes of a file (at most MaxPrefixBytes
/// are needed). `fileSize` is the size of the whole file. Returns false with `error` saying what
/// is wrong and at which byte offset; appends non-fatal problems to `warnings`.
MOCAPVTKIOC3D_EXPORT bool ParseHeaderAndParameters(const std::uint8_t* data, std::size_t size,
                                                   File& file, std::string& error,
                                                   std::vector<std::string>& warnings);

/// Work out the data layout; `fileSize` bounds the frames that can really be read.
MOCAPVTKIOC3D_EXPORT bool ComputeLayout(const File& file, std::uint64_t fileSize, Layout& layout,
                                        std::string& error, std::vector<std::string>& warnings);

/// Events of the EVENT group when it defines any, else of an EVENTS group (BKIN Dexterit-E),
/// otherwise the header's events.
MOCAPVTKIOC3D_EXPORT std::vector<Event> Events(const File& file);

/// Marker labels (POINT:LABELS, LABELS2...), exactly `count` of them, trimmed; a missing label
/// becomes "M<n>" (1-based), and `warnings` says so.
MOCAPVTKIOC3D_EXPORT std::vector<std::string> PointLabels(const File& file, std::size_t count,
                                                          std::vector<std::string>& warnings);
/// Analog channel labels (ANALOG:LABELS...), exactly `count`, trimmed; missing ones "A<n>".
MOCAPVTKIOC3D_EXPORT std::vector<std::string> AnalogLabels(const File& file, std::size_t count,
                                                           std::vector<std::string>& warnings);


/// Where the decoder writes: frame-major points (F*P*3), residuals (F*P, -1 for missing),
/// valid flags (F*P: 0 missing, 1 present) and one array per analog channel (F*S samples,
/// physical units). Null pointers are skipped.
struct Destination
{
  double* Points = nullptr;
  double* Residuals = nullptr;
  std::uint8_t* Valid = nullptr;
  std::vector<double*> Analog;
};

/// Decode `frames` whole frames from `bytes` (frames * layout.FrameBytes bytes) into `out`
/// starting at frame `firstFrame` of the destination. Returns the number of samples whose
/// residual said valid but whose coordinates were not finite (they are stored as missing).
MOCAPVTKIOC3D_EXPORT std::size_t DecodeFrames(const File& file, const Layout& layout,
                                              const std::uint8_t* bytes, std::size_t frames,
                                              std::size_t firstFrame, const Destination& out);

/// A whole file decoded into vectors (tests and the fuzzer use it; the reader streams instead).
struct MOCAPVTKIOC3D_EXPORT Decoded
{
  File Model;
  Layout Shape;
  std::vector<double> Points;
  std::vector<double> Residuals;
  std::vector<std::uint8_t> Valid;
  std::vector<std::vector<double>> Analog;
  std::vector<std::string> Warnings;
};
MOCAPVTKIOC3D_EXPORT bool DecodeBuffer(const std::uint8_t* data, std::size_t size, Decoded& result,
                                       std::string& error);

/// Serialise header and parameter section of `file` as Intel: sets the header's
/// ParameterBlock (2), DataStart and POINT:DATA_START (which must exist) to where the data
/// section will begin. Returns false when the section does not fit the format (> 255 blocks).
MOCAPVTKIOC3D_EXPORT bool SerializeHeaderAndParameters(File& file, std::vector<std::uint8_t>& bytes,
                                                       std::string& error);

/// Encode one frame as Intel float: P points (xyz, residual word; a negative residual word
/// means missing: written as 0, 0, 0, -1) followed by S x C raw analog values (sample-major).
/// `out` must hold (4 * P + S * C) floats.
MOCAPVTKIOC3D_EXPORT void EncodeFloatFrame(const double* xyz, const float* residualWords,
                                           std::size_t points, const float* analog,
                                           std::size_t analogValues, std::uint8_t* out);

/// What EncodeFloatData reads, all frame-major over `Frames` frames of `layout.Points` points:
/// positions (3 per sample), valid flags (0 missing), residuals in units of |POINT:SCALE| (null:
/// 0) and, per analog channel, Frames * S values in physical units.
struct EncodeSource
{
  const double* Points = nullptr;
  const std::uint8_t* Valid = nullptr;
  const double* Residuals = nullptr;
  std::vector<const double*> Analog;
  std::size_t Frames = 0;
};

/**
 * Encode the data section of an Intel float file whose parameters `layout` describes (points,
 * analog channels and samples per frame, each channel's SCALE and OFFSET) and hand it to `sink`
 * in pieces of whole frames (about 4 MB each), then the zeros that pad the file, whose first
 * `headBytes` are the header and parameters, to whole 512-byte blocks. A sample that is missing
 * or not finite is written as missing. `sink` returns false (with `error` set) to stop;
 * `progress` (may be empty) gets the fraction done after each piece.
 */
MOCAPVTKIOC3D_EXPORT bool EncodeFloatData(const Layout& layout, double scale,
  const EncodeSource& source, std::uint64_t headBytes,
  const std::function<bool(const std::uint8_t* bytes, std::size_t size, std::string& error)>& sink,
  const std::function<void(double fraction)>& progress, std::string& error);

/// VAX F_floating (as stored, 4 bytes) to double, exactly.
MOCAPVTKIOC3D_EXPORT double DecFloat(const std::uint8_t* bytes);
} // namespace c3d
} // namespace mocap

#endif
