// Reading and writing takes by file extension: the one place where the applications learn
// which reader or writer handles a format. Add a format here (and only here).
#ifndef MocapTakeIO_h
#define MocapTakeIO_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace CLI
{
class App;
}
class vtkCommand;
class vtkPolyData;
class vtkTable;

namespace mocap
{
namespace app
{
struct ReadOptions
{
  /// Length unit to convert to ("" keeps the file's own unit; "mm", "cm", "m").
  std::string LengthUnit;
  /// The file's length unit, for formats that do not record it (BVH).
  std::string FileUnits;
  /// Name of the take to read from a file that holds several (HDF5); "" for the first.
  std::string TakeName;
};

struct LoadedTake
{
  vtkSmartPointer<vtkPolyData> Take;
  /// Analog channels where the format has them (C3D), else nullptr.
  vtkSmartPointer<vtkTable> Analog;
  /// Short format name, e.g. "BVH", "C3D", "HDF5".
  std::string Format;
  /// Every take the file holds, in order, for formats that hold several (HDF5); else empty.
  std::vector<std::string> TakeNames;
  /// The name of the take that was read, for those formats.
  std::string TakeName;
};

/**
 * Declare the reading options every program that reads a take shares, bound to `options`:
 * `--units` (convert lengths), `--file-units` (the unit of a BVH file) and `--take` (which take
 * of a multi-take .h5). Call it once per program instead of declaring them again.
 */
void AddReadOptions(CLI::App& cli, ReadOptions& options);

/// Lower-case extension of `path` without the dot ("bvh"); "" when there is none.
std::string Extension(const std::string& path);

/**
 * Read the take in `path`. On failure returns false and sets `error` to one line that names
 * the file and the problem (the reader's own message where it gave one). Reports progress
 * through `progress` (may be null).
 */
bool ReadTake(const std::string& path, const ReadOptions& options, LoadedTake& result,
  std::string& error, vtkCommand* progress = nullptr);

/**
 * Write `take` (and `analog`, where the format keeps it) to `path`, by its extension. The file
 * is replaced atomically. On failure returns false and sets `error`.
 */
bool WriteTake(const LoadedTake& take, const std::string& path, std::string& error,
  vtkCommand* progress = nullptr);

/// The extensions ReadTake and WriteTake accept, for help texts.
std::vector<std::string> ReadableExtensions();
std::vector<std::string> WritableExtensions();
} // namespace app
} // namespace mocap

#endif
