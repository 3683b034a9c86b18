// The HDF5 kernel behind vtkMocapHDF5Reader and vtkMocapHDF5Writer: plain buffers in and out,
// no VTK pipeline. It owns HDF5 handles (RAII), keeps HDF5 from printing its error stack and
// turns that stack into one sentence and checks every dataset's declared size against what the
// file really stores before anything is allocated. Files are replaced atomically by the
// writer through mocap::AtomicFile. The layout it serves is Documentation/HDF5Schema.md.
#ifndef MocapHDF5File_h
#define MocapHDF5File_h

#include "MocapVTKIOHDF5Module.h" // for export macro

#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
namespace hdf5
{
/// The HDF5 identifier type (hid_t is int64_t in HDF5 1.10), so that this header needs no
/// HDF5 include.
using Id = std::int64_t;

/// The format version this code writes; a reader accepts any file of the same major version.
constexpr int FormatMajor = 1;
constexpr int FormatMinor = 2;
constexpr const char* FormatVersionAttribute = "mocapvtk_format_version";
constexpr const char* TakesGroup = "takes";

/// Names used inside a take group (Documentation/HDF5Schema.md).
namespace schema
{
constexpr const char* Kind = "mocapvtk_kind"; // "take" on every take group
constexpr const char* Frames = "frames";
constexpr const char* Joints = "joints";
constexpr const char* Points = "points"; // the dataset, and the group attribute F*J
constexpr const char* FrameRate = "frame_rate"; // informational copies of the field data
constexpr const char* StartTime = "start_time";
constexpr const char* PointData = "point_data";
constexpr const char* FieldData = "field_data";
constexpr const char* Analog = "analog";
constexpr const char* Rows = "rows";
// on every array dataset
constexpr const char* Index = "index";
constexpr const char* Name = "name";
constexpr const char* VTKDataType = "vtk_data_type";
constexpr const char* VTKDataTypeName = "vtk_data_type_name";
constexpr const char* VTKClass = "vtk_class";
constexpr const char* Components = "components";
constexpr const char* Tuples = "tuples";
constexpr const char* Values = "values";
constexpr const char* ComponentNames = "component_names";
constexpr const char* Attribute = "attribute";
// format 1.1 (Documentation/HDF5Schema.md, "Format 1.1: decimal numbers, derived arrays")
constexpr const char* Encoding = "encoding";                  // "decimal" (or "bytes": strings)
constexpr const char* DecimalEncoding = "decimal";
constexpr const char* DecimalExponents = "decimal_exponents"; // int64 per column
constexpr const char* Derived = "derived";                    // on an empty placeholder dataset
// format 1.1: the kernel with libm's sin and cos (mocap::bvh::SinCos::Libm), whose last bits
// depend on the CPU; read, no longer written
constexpr const char* BVHForwardKinematics = "bvh_forward_kinematics";
// format 1.2: the kernel with its own sin and cos (SinCos::Portable), the same on every machine
constexpr const char* BVHForwardKinematicsPortable = "bvh_forward_kinematics_portable";
constexpr const char* LengthScale = "length_scale";           // double, on derived `points`
} // namespace schema

/// Owns one HDF5 identifier of any kind and closes it with the matching H5?close.
class MOCAPVTKIOHDF5_EXPORT Handle
{
public:
  Handle() = default;
  explicit Handle(Id id);
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  Id Get() const { return this->Value; }
  bool Valid() const { return this->Value >= 0; }
  void Reset(Id id = -1);
  /// Give up ownership without closing.
  Id Release()
  {
    const Id id = this->Value;
    this->Value = -1;
    return id;
  }

private:
  Id Value = -1;
};

/**
 * While one lives, HDF5 prints nothing (H5Eset_auto off) and its error stack can be read back
 * as a sentence with Message(). The previous automatic error handler is restored afterwards.
 */
class MOCAPVTKIOHDF5_EXPORT ErrorScope
{
public:
  ErrorScope();
  ~ErrorScope();
  ErrorScope(const ErrorScope&) = delete;
  ErrorScope& operator=(const ErrorScope&) = delete;
  /// The current HDF5 error stack as "outer: inner" ("" when it is empty); clears the stack.
  static std::string Message();

private:
  void* OldFunction = nullptr;
  void* OldData = nullptr;
};

/// The HDF5 storage type of one array element, derived from a VTK type id.
enum class ElementKind
{
  Numeric, // a fixed-size native number (H5T_NATIVE_*)
  String,  // variable-length strings
  Unsupported
};

/**
 * The native HDF5 memory type for a VTK data type id (VTK_DOUBLE, VTK_UNSIGNED_CHAR, ...);
 * VTK_BIT is stored as one unsigned char per value. Returns -1 for a type with no fixed-size
 * native equivalent (strings, variants). The returned id is a predefined type: do not close it.
 */
MOCAPVTKIOHDF5_EXPORT Id NativeTypeForVTK(int vtkType);
/// Size in bytes of one stored element of `vtkType` (VTK_BIT: 1), 0 when unsupported.
MOCAPVTKIOHDF5_EXPORT std::size_t ElementSizeForVTK(int vtkType);

/// "1.0" -> 1, 0. Returns false for anything that is not two non-negative integers and a dot.
MOCAPVTKIOHDF5_EXPORT bool ParseVersion(const std::string& text, int& major, int& minor);

/// Is `name` usable as one HDF5 link name (non-empty, no '/', not "." or "..", no NUL)?
MOCAPVTKIOHDF5_EXPORT bool IsValidLinkName(const std::string& name);

///@{
/// Attributes on any HDF5 object. Readers return false and set `error` when the attribute is
/// missing or of the wrong kind. Strings are read from fixed- or variable-length strings.
MOCAPVTKIOHDF5_EXPORT bool HasAttribute(Id object, const char* name);
MOCAPVTKIOHDF5_EXPORT bool WriteStringAttribute(
  Id object, const char* name, const std::string& value, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool WriteStringListAttribute(
  Id object, const char* name, const std::vector<std::string>& values, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool WriteInt64Attribute(
  Id object, const char* name, std::int64_t value, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool WriteDoubleAttribute(
  Id object, const char* name, double value, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool ReadStringAttribute(
  Id object, const char* name, std::string& value, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool ReadStringListAttribute(
  Id object, const char* name, std::vector<std::string>& values, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool ReadInt64Attribute(
  Id object, const char* name, std::int64_t& value, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool WriteInt64ListAttribute(
  Id object, const char* name, const std::vector<std::int64_t>& values, std::string& error);
/// At most `maximumCount` values (more is a damaged file).
MOCAPVTKIOHDF5_EXPORT bool ReadInt64ListAttribute(Id object, const char* name,
  std::vector<std::int64_t>& values, std::size_t maximumCount, std::string& error);
MOCAPVTKIOHDF5_EXPORT bool ReadDoubleAttribute(
  Id object, const char* name, double& value, std::string& error);
///@}

/// The largest number of decimals the decimal encoding uses (10^15 is exact as a double and
/// 2 * 10^15 * |v| stays far inside int64 for every |v| the encoding accepts).
constexpr int MaximumDecimalExponent = 15;

/**
 * Format 1.1's lossless decimal encoding of a rows x columns float64 array (row-major), for
 * numbers that came from text with a few decimals (BVH channels, TRC coordinates). Column c
 * gets the fewest decimals k_c (0..MaximumDecimalExponent) for which every value v of it is
 * exactly q / 10^k_c with q an integer (|q| < 2^52), as an IEEE division gives it back; each
 * value becomes s = 2q, or 1 for -0.0 (so the sign of zero survives); `Deltas` holds
 * s[row] - s[row - 1] along each column (row 0: s itself), which deflate packs far better
 * than the values. Returns false, leaving `out` empty, when any value (NaN, infinity, more
 * decimals, full-precision results of arithmetic) is not such a number: such arrays are
 * stored as doubles. Every value is checked to decode to the same 64 bits.
 */
struct DecimalEncoding
{
  std::vector<std::int64_t> Exponents; // k_c, one per column
  std::vector<std::int64_t> Deltas;    // rows x columns
  bool FitsInt32 = true;               // every delta fits int32: stored as int32
};
MOCAPVTKIOHDF5_EXPORT bool EncodeDecimal(
  const double* values, std::uint64_t rows, std::uint64_t columns, DecimalEncoding& out);

/**
 * The reverse of EncodeDecimal: `deltas` (rows x columns, int32 or int64) and one exponent per
 * column to `out` (rows x columns doubles), on up to `threads` threads (split by columns).
 * Fails (with `error`) on an exponent outside 0..MaximumDecimalExponent or a running sum that
 * leaves the encoding's range, which only a damaged file can hold.
 */
MOCAPVTKIOHDF5_EXPORT bool DecodeDecimal(const std::int32_t* deltas, std::uint64_t rows,
  std::uint64_t columns, const std::vector<std::int64_t>& exponents, double* out, int threads,
  std::string& error);
MOCAPVTKIOHDF5_EXPORT bool DecodeDecimal(const std::int64_t* deltas, std::uint64_t rows,
  std::uint64_t columns, const std::vector<std::int64_t>& exponents, double* out, int threads,
  std::string& error);

/// How a dataset is laid out on disk.
struct StorageOptions
{
  /// Rows per chunk (0 or more than the rows: one chunk for the whole dataset).
  std::uint64_t ChunkRows = 0;
  /// Deflate level 0-9; 0 stores the chunks uncompressed.
  int CompressionLevel = 4;
  /// The same for format 1.1's decimal-encoded datasets (their integer differences). 0 by
  /// default: inflating them cost as much as parsing the text they came from, and undeflated
  /// they are already about half its size (HDF5Schema.md, "Performance").
  int DecimalCompressionLevel = 0;
};

/**
 * Create dataset `name` in `group`: `rows` x `columns` elements of HDF5 memory type
 * `nativeType`, written from `data` (rows * columns elements, row-major, exactly as they are
 * in memory: no conversion, so NaN payloads and every bit survive). Non-empty datasets are
 * chunked by `options.ChunkRows` rows, byte-shuffled and deflated. Returns the dataset open.
 */
MOCAPVTKIOHDF5_EXPORT Handle WriteNumericDataset(Id group, const std::string& name,
  Id nativeType, const void* data, std::uint64_t rows, std::uint64_t columns,
  const StorageOptions& options, std::string& error);

/**
 * Create dataset `name` of `values.size() / columns` x `columns` strings, as fixed-length
 * NUL-padded UTF-8 strings as wide as the longest value. When any value holds a NUL byte the
 * dataset is a compound {int64 length; bytes} instead (attribute `encoding` = "bytes"), so that
 * nothing is cut. No variable-length type is used (see Documentation/HDF5Schema.md: their heap
 * is where damaged files crash HDF5 1.10). Returns the dataset open.
 */
MOCAPVTKIOHDF5_EXPORT Handle WriteStringDataset(Id group, const std::string& name,
  const std::vector<std::string>& values, std::uint64_t columns, const StorageOptions& options,
  std::string& error);

/// What a dataset declares about itself, checked against the bytes the file stores for it.
struct DatasetShape
{
  std::uint64_t Rows = 0;
  std::uint64_t Columns = 0;
  /// Integer, float, fixed-length string, the {length, bytes} byte-string compound, or other.
  enum Class
  {
    Integer,
    Float,
    String,
    Bytes,
    Other
  } TypeClass = Other;
  std::size_t TypeSize = 0;
  bool Signed = false;
};

/**
 * Open dataset `name` in `group` and read its shape: 1-D (rows) or 2-D (rows x columns).
 * Fails when the dataset does not exist, has another rank, or declares more elements than its
 * stored bytes can hold (deflate expands at most about 1032:1; a dataset with no stored bytes
 * must be empty). Nothing is allocated from the declared size.
 */
MOCAPVTKIOHDF5_EXPORT Handle OpenDataset(
  Id group, const std::string& name, DatasetShape& shape, std::string& error);

/// Read the whole numeric dataset into `out` (room for rows * columns elements of
/// `nativeType`). HDF5 converts only when the file's type differs from `nativeType`. The
/// writer's chunks are inflated on `threads` threads (0: all cores).
MOCAPVTKIOHDF5_EXPORT bool ReadNumericDataset(
  Id dataset, Id nativeType, void* out, std::string& error, int threads = 0);

/// Read rows [first, first + count) of a two-dimensional numeric dataset into `out` (room for
/// count * columns elements of `nativeType`), as ReadNumericDataset: when `first` is a
/// multiple of the chunk rows, the writer's chunks are inflated on `threads` threads (0: all
/// cores); otherwise HDF5 reads the rows.
MOCAPVTKIOHDF5_EXPORT bool ReadNumericRows(Id dataset, Id nativeType, std::uint64_t first,
  std::uint64_t count, void* out, std::string& error, int threads = 0);

/// Read a whole string dataset (either encoding) into `values`, row-major.
MOCAPVTKIOHDF5_EXPORT bool ReadStringDataset(
  Id dataset, const DatasetShape& shape, std::vector<std::string>& values, std::string& error);

/// Names of the links in `group`, in creation order where the group tracks it, else by name.
MOCAPVTKIOHDF5_EXPORT bool ListLinks(Id group, std::vector<std::string>& names, std::string& error);

/**
 * The file creation properties of a take file: the root group records no modification time,
 * as no group or dataset does, so the same take always makes the same bytes (batch runs are
 * compared byte for byte).
 */
MOCAPVTKIOHDF5_EXPORT Handle FileCreationList();

/// A group created with link creation order tracked and indexed (so ListLinks keeps order).
MOCAPVTKIOHDF5_EXPORT Handle CreateGroup(Id parent, const std::string& name, std::string& error);

/**
 * Open `path` for reading and check it is a MocapVTK take file of a major version this code
 * reads. Errors name the problem: missing file, a directory, not an HDF5 file (no signature),
 * truncated or damaged, no version attribute (an HDF5 file but not a take file), a malformed
 * or newer version. `version` receives the file's version text.
 */
MOCAPVTKIOHDF5_EXPORT Handle OpenTakeFile(
  const std::string& path, std::string& version, std::string& error);

/// The names of the takes in an open take file, in the order they were written.
MOCAPVTKIOHDF5_EXPORT bool ListTakes(Id file, std::vector<std::string>& names, std::string& error);

/**
 * Whether replacing a file (mocap::AtomicFile::Commit) fsyncs the file and its folder (default
 * true). A caller that writes many files and then makes them all durable at once (the take
 * database: one syncfs before its catalog names them) turns it off around those writes; the
 * rename stays atomic. Forwards to mocap::AtomicFile::SetSyncOnCommit.
 */
MOCAPVTKIOHDF5_EXPORT void SetSyncOnCommit(bool sync);
MOCAPVTKIOHDF5_EXPORT bool GetSyncOnCommit();
} // namespace hdf5
} // namespace mocap

#endif
