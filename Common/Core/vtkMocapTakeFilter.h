/**
 * @class   vtkMocapTakeFilter
 * @brief   Base of the filters that take a take in and give a take out (gap fill, joint
 *          limits, body joints, edits): one way to check the input, copy it for writing,
 *          mark what the filter made, and pass the take's pipeline information on.
 *
 * Input port 0: a take (a vtkPolyData as vtkMocapTake describes). Output port 0: a take.
 *
 * What the base does, so that a subclass writes only its own work:
 * - RequestInformation copies the take information keys (vtkMocapTake::NUMBER_OF_FRAMES,
 *   NUMBER_OF_JOINTS, FRAME_RATE, START_TIME) from input 0 to output 0. A filter that changes
 *   the frames or joints (an edit, a resample) overrides RequestInformation, calls this one,
 *   and then publishes its own values, computed from the keys alone (never by updating the
 *   input). A whole-take filter publishes no TIME_STEPS (see DESIGN.md).
 * - RequestData validates input 0 with mocap::TakeView (an error naming the problem and no
 *   output otherwise; e.g. a vtkCleanPolyData upstream that rebuilt the points) and calls
 *   RequestTake with the bound view.
 * - CopyForWriting makes the output a copy of the input in which the points, `Valid` and
 *   `Orientation` are the filter's own (deep copies) and everything else is shared, so the
 *   input is never changed and the rest of the take (field data, extras) passes through.
 *
 * The rules of a take filter (Documentation/TakeFilters.md): every sample it makes or moves
 * gets `Valid` = mocap::Filled (2); a measured sample it does not mean to change stays bit for
 * bit; what it could not do is reported (a warning, or a report table on a second output port),
 * never silently invented; long work reports progress with UpdateProgress.
 */
#ifndef vtkMocapTakeFilter_h
#define vtkMocapTakeFilter_h

#include "MocapVTKCommonCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

namespace mocap
{
class TakeView;
}

class MOCAPVTKCOMMONCORE_EXPORT vtkMocapTakeFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMocapTakeFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Make `output` a copy of `input` whose points, `Valid` and `Orientation` arrays are deep
   * copies (the filter may write them) while every other array is shared with the input.
   */
  static void CopyForWriting(vtkPolyData* input, vtkPolyData* output);

protected:
  vtkMocapTakeFilter();
  ~vtkMocapTakeFilter() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * The filter's work. `input` is input 0, already validated and bound to `view`; `output` is
   * output 0, empty. Return 1 on success; on failure call vtkErrorMacro and return 0 (the base
   * then leaves the output empty).
   */
  virtual int RequestTake(vtkPolyData* input, const mocap::TakeView& view, vtkPolyData* output,
    vtkInformationVector** inputVector, vtkInformationVector* outputVector) = 0;

private:
  vtkMocapTakeFilter(const vtkMocapTakeFilter&) = delete;
  void operator=(const vtkMocapTakeFilter&) = delete;
};

#endif
