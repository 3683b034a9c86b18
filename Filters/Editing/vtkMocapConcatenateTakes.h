/**
 * @class   vtkMocapConcatenateTakes
 * @brief   Joins two takes with the same joints, the second after the first, blending the seam.
 *
 * Output: the frames of take 0, then those of take 1 (resampled to take 0's rate first if
 * its rate differs, with a warning). With Align, take 1 is turned and moved horizontally to
 * continue from take 0's last root position and heading. Takes with different joints cannot
 * be joined: the error names the joints that differ.
 *
 * Settings: Align (true), BlendFrames (10).
 *
 * Ports as vtkMocapEditFilter: the takes (ports 0, 1), their optional analog tables (ports 2, 3).
 * RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME) computed
 * from the input's information keys alone.
 */
#ifndef vtkMocapConcatenateTakes_h
#define vtkMocapConcatenateTakes_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapEditFilter.h"
#include "vtkPolyData.h" // for the inline input setters

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapConcatenateTakes : public vtkMocapEditFilter
{
public:
  static vtkMocapConcatenateTakes* New();
  vtkTypeMacro(vtkMocapConcatenateTakes, vtkMocapEditFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Turn and move the clip horizontally so that its root continues from the take's root
  /// position and heading, and let what follows it continue from its end (default true).
  vtkSetMacro(Align, bool);
  vtkGetMacro(Align, bool);
  vtkBooleanMacro(Align, bool);
  ///@}

  /// The second take (input port 1).
  void SetSecondTakeData(vtkPolyData* take) { this->SetInputData(1, take); }
  void SetSecondTakeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  /// The second take's analog table (input port 3).
  void SetSecondAnalogData(vtkTable* table);

protected:
  vtkMocapConcatenateTakes();
  ~vtkMocapConcatenateTakes() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
            mocap::edit::EditReport& report, std::string& error) override;

  bool Align = true;

private:
  vtkMocapConcatenateTakes(const vtkMocapConcatenateTakes&) = delete;
  void operator=(const vtkMocapConcatenateTakes&) = delete;
};

#endif
