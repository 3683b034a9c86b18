/**
 * @class   vtkMocapBVHWriter
 * @brief   Writes a take with orientations as a Biovision hierarchy (BVH) file.
 *
 * In: a take (vtkPolyData, see vtkMocapTake) with `Orientation`. Out: the file FileName,
 * written beside the target and renamed over it (never half-written).
 *
 * A take read from BVH (field data `BVH:Channels`, `BVH:Offsets`, `BVH:EndSite`, as
 * vtkMocapBVHReader stores them) is written with its own hierarchy, OFFSETs, channel layout (3
 * or 6 channels, or any other, per joint) and rotation orders. Each joint's channels are
 * solved from the take's global poses: local rotation = parent^-1 * global, split into Euler
 * angles of the joint's own order (on the branch nearest the frame before, so angles do not
 * jump by 360 degrees); position channels = the local translation (replacing OFFSET on their
 * axes, as the reader takes them). Where the original motion row (`BVH:Motion`) still
 * reproduces a joint's pose, its numbers are written as they were, so a BVH read and written
 * unchanged reads back to the same joint angles to the precision written.
 *
 * A take with orientations but no BVH layout gets the default layout: every root has 6
 * channels (Xposition Yposition Zposition Zrotation Xrotation Yrotation), every other joint 3
 * (Zrotation Xrotation Yrotation), or 6 with AllJointsWithPositions; a joint's OFFSET is its
 * position in its parent's frame at the first frame where both are present. Joints without
 * children are written as JOINTs without an End Site. A take whose UpAxis is not Y is turned
 * so that its up axis is BVH's +Y.
 *
 * Lengths are written in the take's Units; a BVH layout in other units (BVH:FileUnits) is
 * scaled to them. Frame Time is the original text while the frame rate is unchanged, else
 * 1/FrameRate to 10 significant digits. A missing sample is written as the frame before (a
 * warning counts them).
 *
 * Errors (the file is not written): a marker-only take ("has no orientations"), a take that
 * is not sound, a joint with more than three rotation channels, a file that cannot be written.
 *
 * Settings: FileName (none); Precision (6: digits after the point, trailing zeros dropped);
 * AllJointsWithPositions (false; default layout only).
 */
#ifndef vtkMocapBVHWriter_h
#define vtkMocapBVHWriter_h

#include "MocapVTKIOBVHModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPolyData;

class MOCAPVTKIOBVH_EXPORT vtkMocapBVHWriter : public vtkWriter
{
public:
  static vtkMocapBVHWriter* New();
  vtkTypeMacro(vtkMocapBVHWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The BVH file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Digits after the decimal point (default 6).
  vtkSetClampMacro(Precision, int, 0, 17);
  vtkGetMacro(Precision, int);
  ///@}

  ///@{
  /// Default layout: give every joint 6 channels, so positions read back exactly (default off).
  vtkSetMacro(AllJointsWithPositions, bool);
  vtkGetMacro(AllJointsWithPositions, bool);
  vtkBooleanMacro(AllJointsWithPositions, bool);
  ///@}

protected:
  vtkMocapBVHWriter();
  ~vtkMocapBVHWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  int Precision = 6;
  bool AllJointsWithPositions = false;

private:
  vtkMocapBVHWriter(const vtkMocapBVHWriter&) = delete;
  void operator=(const vtkMocapBVHWriter&) = delete;
};

#endif
