/**
 * @class   vtkMocapBVHReader
 * @brief   Reads a Biovision hierarchy (BVH) file into a take.
 *
 * Output: a take (see vtkMocapTake) with one joint per ROOT, JOINT and End Site (an End Site
 * is named `<parent>_End`), in the file's depth-first order. Points are the joints' global
 * positions and `Orientation` their global rotations (w, x, y, z), by forward kinematics: a
 * joint's local transform is a translation (OFFSET, replaced on each axis that has a position
 * channel by that channel's value, on the root as on every joint; Documentation/TakeModel.md),
 * then its rotation channels composed in the order the file lists them (so "Zrotation
 * Xrotation Yrotation" is Rz*Rx*Ry); an End Site has its parent's rotation. Valid is 1
 * everywhere. FrameRate is 1/Frame Time, snapped to the integer rate when Frame Time is that
 * rate's period rounded to the digits it was written with. UpAxis is "Y".
 *
 * So that a writer can reproduce the file, field data also holds `BVH:Offsets` (J x 3, file
 * units), `BVH:Channels` (per joint, the channel names separated by spaces), `BVH:EndSite`
 * (per joint, 1 for an End Site), `BVH:FrameTime` (as written) and `BVH:Motion`
 * (frames x channels, the motion rows as read).
 *
 * Settings:
 * - FileName (vtkMocapTakeReader): the file to read.
 * - FileUnits: the length unit the file's numbers are in ("" unknown, default; "mm", "cm",
 *   "m", "in", "ft"). BVH does not record it.
 * - OutputUnits (vtkMocapTakeReader): the unit to convert positions to ("" keeps the file's
 *   numbers, default). Converting needs FileUnits.
 * - NumberOfThreads (vtkMocapTakeReader): threads for parsing and kinematics (default 0: all
 *   cores).
 *
 * RequestInformation reads the hierarchy and the `Frames:` and `Frame Time:` lines only, and
 * publishes the frame count, rate, start time 0 and joint count (vtkMocapTake's keys); the
 * motion rows are read in RequestData. Frames: counts that disagree with the rows are reported
 * as a warning and the rows that are there are read. Any malformed content (an empty `Frame
 * Time:` line included) is an error naming the file and line.
 */
#ifndef vtkMocapBVHReader_h
#define vtkMocapBVHReader_h

#include "MocapVTKIOBVHModule.h" // for export macro
#include "vtkMocapTakeReader.h"

#include <string> // for std::string

class MOCAPVTKIOBVH_EXPORT vtkMocapBVHReader : public vtkMocapTakeReader
{
public:
  static vtkMocapBVHReader* New();
  vtkTypeMacro(vtkMocapBVHReader, vtkMocapTakeReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The length unit of the file's numbers ("" unknown, the default).
  vtkSetStdStringFromCharMacro(FileUnits);
  vtkGetCharFromStdStringMacro(FileUnits);
  ///@}

protected:
  vtkMocapBVHReader() = default;
  ~vtkMocapBVHReader() override = default;

  bool ReadInformation(const std::string& fileName, TakeInformation& information) override;
  bool ReadData(const std::string& fileName, vtkPolyData* take,
    const std::vector<vtkDataObject*>& outputs) override;
  std::string GetSettingsKey() override;

  std::string FileUnits;

private:
  vtkMocapBVHReader(const vtkMocapBVHReader&) = delete;
  void operator=(const vtkMocapBVHReader&) = delete;
};

#endif
