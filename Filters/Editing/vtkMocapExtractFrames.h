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
 * Ports as vtkMocapEditFilter: one take (port 0) and its optional analog table (port 1).
 * RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME) computed
 * from the input's information keys alone.
 */
#ifndef vtkMocapExtractFrames_h
#define vtkMocapExtractFrames_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapEditFilter.h"

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapExtractFrames : public vtkMocapEditFilter
{
public:
  static vtkMocapExtractFrames* New();
  vtkTypeMacro(vtkMocapExtractFrames, vtkMocapEditFilter);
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

protected:
  vtkMocapExtractFrames();
  ~vtkMocapExtractFrames() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
            mocap::edit::EditReport& report, std::string& error) override;

  double Begin = 0.0;
  double End = -1.0;
  bool RangeInSeconds = false;

private:
  vtkMocapExtractFrames(const vtkMocapExtractFrames&) = delete;
  void operator=(const vtkMocapExtractFrames&) = delete;
};

#endif
