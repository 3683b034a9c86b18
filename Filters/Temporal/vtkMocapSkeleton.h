/**
 * @class   vtkMocapSkeleton
 * @brief   The take at one time: joints as points, bones as lines; publishes the take's frame
 *          times as TIME_STEPS so that only this filter re-runs when time changes.
 *
 * What goes in: a take (vtkPolyData, see vtkMocapTake). For a marker take with no
 * `JointParents`, put vtkMocapBodyJoints in front to get bones; otherwise the markers come out
 * as points without lines.
 *
 * What comes out: a vtkPolyData of J points (the joints at the frame nearest to the requested
 * UPDATE_TIME_STEP; the first frame when no time is requested) and one 2-point line per bone
 * (parent -> child, from `JointParents`, in joint order). Point data:
 * - `Orientation` (4 x double, quaternion w, x, y, z), when the take has orientations;
 * - `Valid` (uint8: 0 missing, 1 measured, 2 filled), the active scalars;
 * - `JointName` (string; see PointNames) and `JointIndex` (int);
 * - `Side` (uint8: 0 centre, 1 left, 2 right, from the joint's name, see
 *   mocap::skeleton::JointSide) and `Head` (uint8: 1 for the head joint).
 * Field data: `Frame` (vtkIdType), `Time` (double, seconds), and the take's `FrameRate`,
 * `StartTime`, `Units`, `UpAxis`, `JointNames`, `JointParents` passed through. The output's
 * DATA_TIME_STEP is the time of the frame shown (StartTime + Frame / FrameRate), so
 * vtkTemporalInterpolator interpolates between the two frames around a requested time.
 *
 * Pipeline information: TIME_STEPS = StartTime + f / FrameRate for f = 0 .. F - 1 and
 * TIME_RANGE = [first, last]. They are computed from the take information keys
 * (vtkMocapTake::NUMBER_OF_FRAMES, FRAME_RATE, START_TIME) when the input publishes them, and
 * otherwise from the input data object when it is already there (e.g. SetInputData). The time
 * request is not passed upstream, so scrubbing re-executes this filter only.
 *
 * Settings:
 * - KeepMissingBones (default false): when false, a bone with a missing end (Valid 0) is left
 *   out, so a gap does not draw a line to wherever the missing sample is stored; when true
 *   every frame has the same lines (a fixed topology).
 * - PointNames (default true): the `JointName` string array in point data. VTK 9.1's
 *   vtkTemporalInterpolator dereferences every point array as numeric and crashes on a string
 *   array: turn PointNames off in front of it (`JointIndex` indexes field data `JointNames`).
 *
 * This interface is what the ParaView plugin exposes; keep it stable.
 */
#ifndef vtkMocapSkeleton_h
#define vtkMocapSkeleton_h

#include "MocapVTKFiltersTemporalModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MOCAPVTKFILTERSTEMPORAL_EXPORT vtkMocapSkeleton : public vtkPolyDataAlgorithm
{
public:
  static vtkMocapSkeleton* New();
  vtkTypeMacro(vtkMocapSkeleton, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Keep bones whose ends are missing (default false).
  vtkSetMacro(KeepMissingBones, bool);
  vtkGetMacro(KeepMissingBones, bool);
  vtkBooleanMacro(KeepMissingBones, bool);
  ///@}

  ///@{
  /// Names of the joints as point data `JointName` (default true).
  vtkSetMacro(PointNames, bool);
  vtkGetMacro(PointNames, bool);
  vtkBooleanMacro(PointNames, bool);
  ///@}

  /// The frame shown by the last execution (-1 before the first).
  vtkGetMacro(LastFrame, vtkIdType);

protected:
  vtkMocapSkeleton() = default;
  ~vtkMocapSkeleton() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool KeepMissingBones = false;
  bool PointNames = true;
  vtkIdType LastFrame = -1;

private:
  vtkMocapSkeleton(const vtkMocapSkeleton&) = delete;
  void operator=(const vtkMocapSkeleton&) = delete;
};

#endif
