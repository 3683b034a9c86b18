/**
 * @class   vtkMocapInsertTake
 * @brief   Pastes a take (port 1) into another (port 0) before a frame, blending both seams.
 *
 * Output: take 0's frames before At, then the clip, then the rest of take 0. The clip must
 * have the same joints (the error names those that differ); a clip at another frame rate is
 * resampled to take 0's rate first (with a warning). With Align, the clip is turned about the
 * up axis and moved horizontally to continue from take 0's root at frame At - 1 (pasted at 0:
 * to lead into frame 0), and the rest of take 0 continues from the clip's end. Both seams are
 * blended over BlendFrames frames on each side. Events and analog samples of both takes come
 * along at their new times.
 *
 * Settings: At (0; frames, or seconds with AtInSeconds; a negative At appends), AtInSeconds
 * (false), Align (true), BlendFrames (10).
 *
 * Ports as vtkMocapEditFilter: take 0 and the clip (ports 0, 1), their optional analog tables
 * (ports 2, 3). RequestInformation publishes the new NUMBER_OF_FRAMES (and FRAME_RATE, START_TIME)
 * computed from the input's information keys alone.
 */
#ifndef vtkMocapInsertTake_h
#define vtkMocapInsertTake_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapEditFilter.h"
#include "vtkPolyData.h" // for the inline input setters

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapInsertTake : public vtkMocapEditFilter
{
public:
  static vtkMocapInsertTake* New();
  vtkTypeMacro(vtkMocapInsertTake, vtkMocapEditFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Where the clip goes: before frame At (or the frame at At seconds); negative appends.
  vtkSetMacro(At, double);
  vtkGetMacro(At, double);
  vtkSetMacro(AtInSeconds, bool);
  vtkGetMacro(AtInSeconds, bool);
  vtkBooleanMacro(AtInSeconds, bool);
  ///@}

  ///@{
  /// Turn and move the clip horizontally so that its root continues from the take's root
  /// position and heading, and let what follows it continue from its end (default true).
  vtkSetMacro(Align, bool);
  vtkGetMacro(Align, bool);
  vtkBooleanMacro(Align, bool);
  ///@}

  /// The clip (input port 1).
  void SetClipData(vtkPolyData* clip) { this->SetInputData(1, clip); }
  void SetClipConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  /// The clip's analog table (input port 3).
  void SetClipAnalogData(vtkTable* table);

protected:
  vtkMocapInsertTake();
  ~vtkMocapInsertTake() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
            mocap::edit::EditReport& report, std::string& error) override;

  double At = 0.0;
  bool AtInSeconds = false;
  bool Align = true;

private:
  vtkMocapInsertTake(const vtkMocapInsertTake&) = delete;
  void operator=(const vtkMocapInsertTake&) = delete;
};

#endif
