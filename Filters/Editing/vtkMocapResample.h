/**
 * @class   vtkMocapResample
 * @brief   Resamples a take to a new frame rate: positions by a cubic, orientations by slerp.
 *
 * Output: the take at FrameRate Hz over the same duration ((F - 1) / rate seconds): positions
 * by Catmull-Rom cubic interpolation, orientations by slerp (shortest path). A sample that
 * falls on an input sample is that sample, bit for bit, with its Valid flag; an interpolated
 * one is Valid 2; one between a missing sample and another is missing (NaN, Valid 0). Other
 * point data and per-frame field data take the nearest frame. The analog channels are
 * resampled by their own rate ratio (the same samples per frame, cubic). Events keep their
 * times.
 *
 * Settings: FrameRate (0: must be set; Hz).
 *
 * Ports as vtkMocapEditFilter: one take (port 0) and its optional analog table (port 1).
 * RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME) computed
 * from the input's information keys alone.
 */
#ifndef vtkMocapResample_h
#define vtkMocapResample_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapEditFilter.h"

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapResample : public vtkMocapEditFilter
{
public:
  static vtkMocapResample* New();
  vtkTypeMacro(vtkMocapResample, vtkMocapEditFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The new frame rate in Hz (required).
  vtkSetMacro(FrameRate, double);
  vtkGetMacro(FrameRate, double);
  ///@}

protected:
  vtkMocapResample();
  ~vtkMocapResample() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
            mocap::edit::EditReport& report, std::string& error) override;

  double FrameRate = 0.0;

private:
  vtkMocapResample(const vtkMocapResample&) = delete;
  void operator=(const vtkMocapResample&) = delete;
};

#endif
