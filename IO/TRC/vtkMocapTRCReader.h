/**
 * @class   vtkMocapTRCReader
 * @brief   Reads a TRC (Track Row Column) marker file into a marker-only take.
 *
 * In: a TRC file as written by OpenSim, Motion Analysis (Cortex/EVaRT), Mokka, FiLMBOX and
 * others (Documentation/TRC.md lists the variants: tab- or space-separated headers, doubled
 * tabs, NaN in any letter case or blank fields for missing markers, E-notation, a negative
 * start time, CR LF, marker names with spaces, header counts that disagree with the rows).
 *
 * Out: a take (vtkPolyData, see vtkMocapTake) with one joint per marker and no parents, no
 * Orientation array; Valid 0 and NaN coordinates where a marker is missing (NaN or blank in
 * the file, or a row shorter than the header). Field data: `FrameRate` = DataRate,
 * `StartTime` = the first row's Time, `Units` from the header ("mm", "m", ...), `UpAxis` "Y"
 * (OpenSim's convention; TRC does not say), `SourceFormat` "TRC", `SourceFile`, and to let
 * vtkMocapTRCWriter reproduce the file: `CameraRate` (double), `FrameNumbers` and
 * `FrameTimes` (double, F tuples: the Frame# and Time columns as read), `TRC:PathFileType` and
 * `TRC:HeaderKeys` / `TRC:HeaderValues` (strings, lines 1 to 3 as written), `TRC:BlankSamples`
 * (vtkIdType: samples f*J+j that were blank rather than NaN), `TRC:LineEnding` ("LF"/"CRLF").
 *
 * Oddities the reader can read past are reported with vtkWarningMacro (the whole file is still
 * read); a file it cannot read gives vtkErrorMacro naming the file and the line, an error code
 * (GetErrorCode) and an empty output.
 *
 * Settings (vtkMocapTakeReader): FileName (default none); OutputUnits (default "": the
 * file's own unit). RequestInformation reads lines 1 to 5 and the first row only (NumFrames,
 * DataRate, the marker names, the first Time); a header whose NumFrames is missing or more than
 * the file could hold is checked by reading the whole file. The rows are read in RequestData,
 * again only when the file's name, size or modification time or a setting change.
 */
#ifndef vtkMocapTRCReader_h
#define vtkMocapTRCReader_h

#include "MocapVTKIOTRCModule.h" // for export macro
#include "vtkMocapTakeReader.h"

class MOCAPVTKIOTRC_EXPORT vtkMocapTRCReader : public vtkMocapTakeReader
{
public:
  static vtkMocapTRCReader* New();
  vtkTypeMacro(vtkMocapTRCReader, vtkMocapTakeReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * 1 when `fileName` starts like a TRC file (its first line begins with PathFileType).
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkMocapTRCReader() = default;
  ~vtkMocapTRCReader() override = default;

  bool ReadInformation(const std::string& fileName, TakeInformation& information) override;
  bool ReadData(const std::string& fileName, vtkPolyData* take,
    const std::vector<vtkDataObject*>& outputs) override;

private:
  vtkMocapTRCReader(const vtkMocapTRCReader&) = delete;
  void operator=(const vtkMocapTRCReader&) = delete;
};

#endif
