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
 * Ports as vtkMocapEditFilter; the range as vtkMocapFrameRangeFilter: one take (port 0) and its optional analog table (port 1).
 * RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME) computed
 * from the input's information keys alone.
 */
#ifndef vtkMocapRemoveFrames_h
#define vtkMocapRemoveFrames_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapFrameRangeFilter.h"

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapRemoveFrames : public vtkMocapFrameRangeFilter
{
public:
  static vtkMocapRemoveFrames* New();
  vtkTypeMacro(vtkMocapRemoveFrames, vtkMocapFrameRangeFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Move the frames after the cut so that the root continues its path (default true).
  vtkSetMacro(Align, bool);
  vtkGetMacro(Align, bool);
  vtkBooleanMacro(Align, bool);
  ///@}

protected:
  vtkMocapRemoveFrames();
  ~vtkMocapRemoveFrames() override = default;

  bool OutputInformation(const mocap::edit::FrameRange& range,
                         mocap::edit::TakeInfo& info) override;
  bool EditRange(const mocap::edit::Clip& input, const mocap::edit::FrameRange& range,
                 mocap::edit::Clip& output, mocap::edit::EditReport& report,
                 std::string& error) override;

  bool Align = true;

private:
  vtkMocapRemoveFrames(const vtkMocapRemoveFrames&) = delete;
  void operator=(const vtkMocapRemoveFrames&) = delete;
};

#endif
