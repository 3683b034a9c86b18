/**
 * @class   vtkMocapEditFilter
 * @brief   Base of the edit filters: takes and their analog tables in, an edited take and its
 *          analog table out.
 *
 * Input port 0: the take. Subclasses with a second take (vtkMocapInsertTake,
 * vtkMocapConcatenateTakes) read it on port 1. The analog tables (vtkTable, as
 * vtkMocapC3DReader's port 1; optional) follow the takes: port 1 for a one-take filter, ports
 * 2 and 3 for a two-take filter. Output port 0: the edited take; port 1: its analog table
 * (empty when the inputs had none).
 *
 * Everything belonging to the frames goes with them (MocapTakeSplice.h): point data,
 * per-frame field data, events (or a warning naming those cut), analog channels at their own
 * rate, the C3D frame and event parameters; the take's `History` gets one line. Notes (events
 * dropped, a clip resampled) are reported with vtkWarningMacro.
 *
 * Settings shared by the subclasses that join takes: BlendFrames (10), frames re-interpolated
 * on each side of a seam, marked Valid 2.
 */
#ifndef vtkMocapEditFilter_h
#define vtkMocapEditFilter_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapTakeFilter.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkTable;

namespace mocap
{
namespace edit
{
struct Clip;
struct EditReport;
}
}

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapEditFilter : public vtkMocapTakeFilter
{
public:
  vtkTypeMacro(vtkMocapEditFilter, vtkMocapTakeFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Frames re-interpolated on each side of a seam (default 10).
  vtkSetClampMacro(BlendFrames, int, 0, 100000);
  vtkGetMacro(BlendFrames, int);
  ///@}

  ///@{
  /// The analog table of the (first) take.
  void SetAnalogInputData(vtkTable* table);
  void SetAnalogInputConnection(vtkAlgorithmOutput* output);
  ///@}

  /// The edited take's analog table (output port 1).
  vtkTable* GetAnalogOutput();

protected:
  /// `takes` inputs (1 or 2), each with an optional analog table port after them.
  explicit vtkMocapEditFilter(int takes = 1);
  ~vtkMocapEditFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestTake(vtkPolyData* input, const mocap::TakeView& view, vtkPolyData* output,
                  vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  /**
   * The edit: `inputs` holds the takes (with their analog tables) in port order. Fill
   * `output`; on failure set `error` and return false.
   */
  virtual bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
                    mocap::edit::EditReport& report, std::string& error) = 0;

  int NumberOfTakes = 1;
  int BlendFrames = 10;

private:
  vtkMocapEditFilter(const vtkMocapEditFilter&) = delete;
  void operator=(const vtkMocapEditFilter&) = delete;
};

#endif
