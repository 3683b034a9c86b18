// Takes built by hand for the HDF5 tests, bit-exact comparison of takes, and small HDF5 edits
// that damage a good file in one precise way.
#ifndef MocapHDF5TestTakes_h
#define MocapHDF5TestTakes_h

#include "vtkSmartPointer.h"

#include <cstdint>
#include <string>

class vtkAbstractArray;
class vtkFieldData;
class vtkPolyData;
class vtkTable;

namespace mocap
{
namespace testing
{
/// A quiet NaN with a payload, to check that NaN bits survive, not only NaN-ness.
double PayloadNaN();

/**
 * A take of `frames` x `joints` with a chain skeleton, frame rate 120, start time 0.25,
 * units "mm", up axis "Z", positions that are not round numbers, Valid flags cycling through
 * 1, 2 and 0 (missing samples have PayloadNaN() coordinates), orientations unless `markerOnly`,
 * and, when `extras`, point-data arrays of several VTK types (float, int, uint8 with 2
 * components, double with 6 named components, bit, id) and field-data arrays (strings with
 * UTF-8, an empty string and a NUL byte, names with ':' and '/', an unnamed array, short,
 * unsigned short, signed char, long long, unsigned int, a per-frame int array).
 * `seed` changes every value.
 */
vtkSmartPointer<vtkPolyData> MakeTake(
  vtkIdType frames, int joints, bool markerOnly, bool extras, int seed);

/// Two analog channels (double, float) of `rows` rows and a string column.
vtkSmartPointer<vtkTable> MakeAnalog(vtkIdType rows, int seed);

/// An empty string when the arrays are the same in class, name, type, shape, component names
/// and every byte of their values; otherwise what differs.
std::string CompareArrays(vtkAbstractArray* a, vtkAbstractArray* b);
std::string CompareFieldData(vtkFieldData* a, vtkFieldData* b);
/// Points, point data (with active attributes) and field data, byte for byte.
std::string CompareTakes(vtkPolyData* a, vtkPolyData* b);
std::string CompareTables(vtkTable* a, vtkTable* b);

/// The whole content of a file ("" when it cannot be read).
std::string FileBytes(const std::string& path);
/// Number of entries in `folder` whose name contains `part`.
int CountEntries(const std::string& folder, const std::string& part);

///@{
/// Edits of an existing HDF5 file, for the bad-input tests. Each returns false on failure.
/// A fixed-length string attribute, or a variable-length one when `variableLength`.
bool SetStringAttribute(const std::string& file, const std::string& object,
  const std::string& name, const std::string& value, bool variableLength = false);
bool SetInt64Attribute(const std::string& file, const std::string& object,
  const std::string& name, std::int64_t value);
/// Replace dataset `path` by an unwritten chunked dataset of `rows` x `columns` doubles.
bool ReplaceWithUnwrittenDataset(
  const std::string& file, const std::string& path, std::uint64_t rows, std::uint64_t columns);
/// Replace dataset `path` by a written dataset of `rows` x `columns` doubles (all 1.0), keeping
/// the attributes the reader needs as given.
bool ReplaceWithDataset(const std::string& file, const std::string& path, std::uint64_t rows,
  std::uint64_t columns);
/// Write a plain HDF5 file with one dataset and no MocapVTK attributes.
bool WritePlainHDF5(const std::string& file);
/// Flip one byte (xor 0x5a) in the middle of stored chunk `chunk` of dataset `path` (a
/// chunk of more than 100 bytes): its Fletcher-32 then fails. False when there is none.
bool FlipByteInChunk(const std::string& file, const std::string& path, unsigned chunk);
///@}
} // namespace testing
} // namespace mocap

#endif
