/**
 * @class   vtkMocapTrajectories
 * @brief   The paths of chosen joints over a time window, as polylines split at gaps.
 *
 * What goes in: a take (vtkPolyData, see vtkMocapTake).
 *
 * What comes out: a vtkPolyData with, for every chosen joint, one polyline per run of frames
 * in the window where the joint is present (Valid != 0); a run of one frame is a vertex. Point
 * data: `Time` (double, seconds) and `Valid` (uint8, so filled stretches can be coloured).
 * Cell data: `JointIndex` (int) and `JointName` (string). Field data: the take's `Units` and
 * `UpAxis`.
 *
 * Settings:
 * - Joints (default "" = all): comma-separated joint names. An unknown name is an error.
 * - StartTime, EndTime (seconds, default 0 and -1): the window [StartTime, EndTime]; when
 *   EndTime < StartTime the window is the whole take.
 */
#ifndef vtkMocapTrajectories_h
#define vtkMocapTrajectories_h

#include "MocapVTKFiltersTemporalModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MOCAPVTKFILTERSTEMPORAL_EXPORT vtkMocapTrajectories : public vtkPolyDataAlgorithm
{
public:
  static vtkMocapTrajectories* New();
  vtkTypeMacro(vtkMocapTrajectories, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Comma-separated joint names ("" or null: every joint).
  vtkSetStringMacro(Joints);
  vtkGetStringMacro(Joints);
  ///@}

  ///@{
  /// The time window in seconds; EndTime < StartTime means the whole take.
  vtkSetMacro(StartTime, double);
  vtkGetMacro(StartTime, double);
  vtkSetMacro(EndTime, double);
  vtkGetMacro(EndTime, double);
  ///@}

protected:
  vtkMocapTrajectories() = default;
  ~vtkMocapTrajectories() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* Joints = nullptr;
  double StartTime = 0.0;
  double EndTime = -1.0;

private:
  vtkMocapTrajectories(const vtkMocapTrajectories&) = delete;
  void operator=(const vtkMocapTrajectories&) = delete;
};

#endif
