/**
 * @class   vtkMocapRemoveFrames
 * @brief   Cuts a range of frames out of a take and closes it up, blending the seam.
 *
 * Output: the input without frames [Begin, End). Frames after the cut move up (StartTime
 * stays, unless the cut starts at frame 0, when the first frame kept keeps its time). The
 * BlendFrames frames on each side of the seam are re-interpolated from the frames just outside
 * that window and marked Valid 2. With Align (default on) the frames after the cut are first
 * turned about the up axis and moved horizontally so that the root continues its path from
 * the frame before the cut (its own step into the first frame kept, heading continued); off,
 * they stay where they were. Events in the cut are dropped with a warning.
 *
 * Settings: Begin (0), End (-1: the end), RangeInSeconds (false), Align (true),
 * BlendFrames (10).
 *
 * Ports as vtkMocapEditFilter: one take (port 0) and its optional analog table (port 1).
 * RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME) computed
 * from the input's information keys alone.
 */
#ifndef vtkMocapRemoveFrames_h
#define vtkMocapRemoveFrames_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapEditFilter.h"

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapRemoveFrames : public vtkMocapEditFilter
{
public:
  static vtkMocapRemoveFrames* New();
  vtkTypeMacro(vtkMocapRemoveFrames, vtkMocapEditFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The range [Begin, End): frames from 0, or seconds of the take's own time when
  /// RangeInSeconds is on. End < 0 (the default) means the end of the take. Begin default 0.
  vtkSetMacro(Begin, double);
  vtkGetMacro(Begin, double);
  vtkSetMacro(End, double);
  vtkGetMacro(End, double);
  vtkSetMacro(RangeInSeconds, bool);
  vtkGetMacro(RangeInSeconds, bool);
  vtkBooleanMacro(RangeInSeconds, bool);
  ///@}

  ///@{
  /// Move the frames after the cut so that the root continues its path (default true).
  vtkSetMacro(Align, bool);
  vtkGetMacro(Align, bool);
  vtkBooleanMacro(Align, bool);
  ///@}

protected:
  vtkMocapRemoveFrames();
  ~vtkMocapRemoveFrames() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
            mocap::edit::EditReport& report, std::string& error) override;

  double Begin = 0.0;
  double End = -1.0;
  bool RangeInSeconds = false;
  bool Align = true;

private:
  vtkMocapRemoveFrames(const vtkMocapRemoveFrames&) = delete;
  void operator=(const vtkMocapRemoveFrames&) = delete;
};

#endif
