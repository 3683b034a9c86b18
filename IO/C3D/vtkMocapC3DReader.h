/**
 * @class   vtkMocapC3DReader
 * @brief   Reads a C3D file (any processor format, integer or float) into a take and a table.
 *
 * In: a `.c3d` file (FileName). Out:
 * * port 0, a marker-only take (see vtkMocapTake): POINT:USED markers named from POINT:LABELS
 *   (LABELS2... too; subject prefixes kept), F*P double points, point data `Valid` (0 where the
 *   residual word is negative, and there the coordinates are NaN) and `Residual` (the residual
 *   in length units, -1 for a missing sample); field data `FrameRate` (POINT:RATE), `StartTime`
 *   ((first frame - 1) / rate), `Units` (POINT:UNITS), `UpAxis` (from POINT:Y_SCREEN, e.g.
 *   "+Z" gives "Z"; "Z" when absent), `JointParents` all -1; events as `EventLabels`,
 *   `EventTimes` (s), `EventContexts`, `EventDescriptions` (the EVENT group when it has events,
 *   otherwise the header's events); `AnalogChannels` (int) and `AnalogRate` (Hz); and the whole
 *   parameter section, every group and parameter in file order with type, dimensions,
 *   description and locked flag, as described in Documentation/C3D.md ("C3D:GROUP:PARAM"
 *   arrays plus the `C3D:Entries` directory), so that vtkMocapC3DWriter reproduces it.
 * * port 1, a vtkTable of the analog channels, one row per analog sample: column `Time` (s)
 *   first, then one double column per channel (ANALOG:LABELS) in physical units,
 *   (value - OFFSET) * SCALE * GEN_SCALE. Its field data holds `Units` and `Descriptions`
 *   (one string per channel).
 *
 * Header counts that disagree with the parameters or with the file length are reported with
 * vtkWarningMacro and the reader delivers what is really there. A file that cannot be read
 * gives vtkErrorMacro (naming the file and the byte offset), an error code and empty outputs.
 *
 * RequestInformation reads the header and the parameter section only (at most 255 blocks) and
 * publishes the take's frame count (the complete frames the file holds), rate, start time and
 * marker count (vtkMocapTake's keys); the data section is read in RequestData.
 *
 * Settings: FileName (none; vtkMocapTakeReader); OutputUnits ("" keeps POINT:UNITS; the points
 * and `Residual` are converted); ReadAnalog (true: fill port 1; false leaves it empty).
 */
#ifndef vtkMocapC3DReader_h
#define vtkMocapC3DReader_h

#include "MocapVTKIOC3DModule.h" // for export macro
#include "vtkMocapTakeReader.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkTable;

class MOCAPVTKIOC3D_EXPORT vtkMocapC3DReader : public vtkMocapTakeReader
{
public:
  static vtkMocapC3DReader* New();
  vtkTypeMacro(vtkMocapC3DReader, vtkMocapTakeReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Whether to read the analog channels into output port 1 (default true).
  vtkSetMacro(ReadAnalog, bool);
  vtkGetMacro(ReadAnalog, bool);
  vtkBooleanMacro(ReadAnalog, bool);
  ///@}

  /// The analog table (output port 1).
  vtkTable* GetAnalogOutput();

  /// True when `path` starts like a C3D file (header key 0x50, known processor).
  static bool CanReadFile(const char* path);

protected:
  vtkMocapC3DReader();
  ~vtkMocapC3DReader() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  bool ReadInformation(const std::string& fileName, TakeInformation& information) override;
  bool ReadData(const std::string& fileName, vtkPolyData* take,
    const std::vector<vtkDataObject*>& outputs) override;
  std::string GetSettingsKey() override;

  bool ReadAnalog = true;

private:
  vtkMocapC3DReader(const vtkMocapC3DReader&) = delete;
  void operator=(const vtkMocapC3DReader&) = delete;
};

#endif
