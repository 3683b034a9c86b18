/**
 * @class   vtkMocapExtractFrames
 * @brief   Copies a range of frames of a take (everything that belongs to them).
 *
 * Output: frames [Begin, End) of the input take, StartTime that of frame Begin (the frames
 * keep their times), events inside the range (the others are dropped with a warning), the
 * analog samples of those frames, the C3D frame parameters updated, a History line.
 *
 * Settings: Begin (0), End (-1: the end), RangeInSeconds (false).
 *
 * Ports as vtkMocapEditFilter; the range as vtkMocapFrameRangeFilter: one take (port 0) and its optional analog table (port 1).
 * RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME) computed
 * from the input's information keys alone.
 */
#ifndef vtkMocapExtractFrames_h
#define vtkMocapExtractFrames_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapFrameRangeFilter.h"

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapExtractFrames : public vtkMocapFrameRangeFilter
{
public:
  static vtkMocapExtractFrames* New();
  vtkTypeMacro(vtkMocapExtractFrames, vtkMocapFrameRangeFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;


protected:
  vtkMocapExtractFrames();
  ~vtkMocapExtractFrames() override = default;

  bool OutputInformation(const mocap::edit::FrameRange& range,
                         mocap::edit::TakeInfo& info) override;
  bool EditRange(const mocap::edit::Clip& input, const mocap::edit::FrameRange& range,
                 mocap::edit::Clip& output, mocap::edit::EditReport& report,
                 std::string& error) override;

private:
  vtkMocapExtractFrames(const vtkMocapExtractFrames&) = delete;
  void operator=(const vtkMocapExtractFrames&) = delete;
};

#endif
