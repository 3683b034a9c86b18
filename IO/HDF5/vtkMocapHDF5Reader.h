/**
 * @class   vtkMocapHDF5Reader
 * @brief   Reads a take (and its analog channels) from the project's take file, .h5.
 *
 * Input: FileName, a file written by vtkMocapHDF5Writer (layout: Documentation/HDF5Schema.md),
 * of format version 1.x. A file can hold several takes; TakeName chooses one ("" = the first).
 *
 * Output port 0: the take (vtkPolyData, see vtkMocapTake), with every point-data and
 * field-data array rebuilt in its written order with its name, VTK type, components and bits.
 * Output port 1: a vtkTable of the take's analog channels (empty when the take has none).
 *
 * RequestInformation opens the file, checks its version, lists its takes (GetTakeNames),
 * checks the chosen take's frame and joint counts and publishes them with its frame rate and
 * start time (the take group's attributes; vtkMocapTake's keys) without reading a dataset;
 * RequestData reads the arrays. Both are cached (vtkMocapTakeReader) by file name, size and
 * modification time and the reader's settings, so an unchanged file is not read twice.
 *
 * Bad input (a missing file, a directory, an empty, truncated or non-HDF5 file, an HDF5 file
 * that is not a take file, a newer major version, datasets whose sizes disagree with the take's
 * attributes or with the bytes the file stores, a missing take) gives one vtkErrorMacro naming
 * the file and the problem, sets ErrorCode, and leaves both outputs empty. Every dataset's
 * declared size is checked before anything is allocated for it.
 *
 * FrameStride (1): read only every FrameStride-th frame (frames 0, k, 2k, ...), e.g. a quick
 * preview of a long take. Every per-frame array (points and point data; field-data arrays with
 * one tuple per frame, such as `BVH:Motion`, `FrameTimes`, `FrameNumbers`) keeps those frames,
 * the frame rate (attribute, information key and `FrameRate`) is divided by k, and a format
 * 1.1 BVH take's points and orientations are computed for those frames only. The stored
 * datasets are read in blocks of rows, so memory is about the strided take's, not the whole
 * take's. The analog table is left empty. 1 reads every frame.
 *
 * Settings: FileName (vtkMocapTakeReader), TakeName (""), FrameStride (1), OutputUnits (""
 * keeps the take's).
 */
#ifndef vtkMocapHDF5Reader_h
#define vtkMocapHDF5Reader_h

#include "MocapVTKIOHDF5Module.h" // for export macro
#include "vtkMocapTakeReader.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class vtkStringArray;
class vtkTable;

class MOCAPVTKIOHDF5_EXPORT vtkMocapHDF5Reader : public vtkMocapTakeReader
{
public:
  static vtkMocapHDF5Reader* New();
  vtkTypeMacro(vtkMocapHDF5Reader, vtkMocapTakeReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The take to read; "" (the default) reads the first take in the file.
  vtkSetStringMacro(TakeName);
  vtkGetStringMacro(TakeName);
  ///@}

  ///@{
  /// Read every FrameStride-th frame only (1, the default: every frame). See the class notes.
  vtkSetClampMacro(FrameStride, int, 1, 1 << 30);
  vtkGetMacro(FrameStride, int);
  ///@}

  /// The names of the takes in the file, in the order they were written (after
  /// UpdateInformation() or Update(); empty when the file could not be read).
  vtkStringArray* GetTakeNames();

  /// The name of the take the last update read (useful when TakeName is "").
  const char* GetCurrentTakeName() { return this->CurrentTakeName.c_str(); }

  /**
   * Fill `names` with the takes in `fileName`. Returns false (and reports the problem with
   * vtkErrorMacro) when the file is not a readable take file.
   */
  static bool ListTakes(const char* fileName, vtkStringArray* names);

  /// The analog channels (output port 1).
  vtkTable* GetAnalogOutput();

protected:
  vtkMocapHDF5Reader();
  ~vtkMocapHDF5Reader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  bool ReadInformation(const std::string& fileName, TakeInformation& information) override;
  bool ReadData(const std::string& fileName, vtkPolyData* take,
    const std::vector<vtkDataObject*>& outputs) override;
  std::string GetSettingsKey() override;

  char* TakeName = nullptr;
  int FrameStride = 1;

private:
  vtkMocapHDF5Reader(const vtkMocapHDF5Reader&) = delete;
  void operator=(const vtkMocapHDF5Reader&) = delete;

  bool ReadTake(const std::string& fileName, vtkPolyData* take, vtkTable* analog,
    std::string& error);

  vtkSmartPointer<vtkStringArray> TakeNames;
  std::string CurrentTakeName;
};

#endif
