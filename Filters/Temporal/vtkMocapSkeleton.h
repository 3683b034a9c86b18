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
 * `StartTime`, `Units`, `UpAxis`, `JointNames` (the names: `JointIndex` indexes them),
 * `JointParents` passed through. The output's DATA_TIME_STEP is the time of the frame shown,
 * so vtkTemporalInterpolator interpolates between the two frames around a requested time.
 *
 * The take's frame times: its field data `FrameTimes` when that holds one increasing time per
 * frame (a TRC or sensor table whose rows keep their own, possibly irregular, times), else
 * StartTime + f / FrameRate. Pipeline information: TIME_STEPS = those F times and TIME_RANGE
 * = [first, last]. RequestInformation brings the input up to date once to learn them (the
 * whole take is needed for any time anyway); with no input data, the take information keys
 * (vtkMocapTake::NUMBER_OF_FRAMES, FRAME_RATE, START_TIME) give regular times. The time
 * request is not passed upstream, so scrubbing re-executes this filter only.
 *
 * Settings:
 * - KeepMissingBones (default false): when false, a bone with a missing end (Valid 0) is left
 *   out, so a gap does not draw a line to wherever the missing sample is stored; when true
 *   every frame has the same lines (a fixed topology).
 * - PointNames (default false): also a `JointName` string array in point data. Off by
 *   default because VTK 9.1's vtkTemporalInterpolator takes every point array as numeric and
 *   crashes on a string array; the names are always in field data `JointNames`, indexed by
 *   point data `JointIndex`.
 *
 * This interface is what the ParaView plugin exposes; keep it stable.
 */
#ifndef vtkMocapSkeleton_h
#define vtkMocapSkeleton_h

#include "MocapVTKFiltersTemporalModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for std::vector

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
  /// Names of the joints also as point data `JointName` (default false; see above).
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
  bool PointNames = false;
  vtkIdType LastFrame = -1;

private:
  // The frame times of the take last executed on (see FrameTimesOf), and what they belong to.
  std::vector<double> Times;
  vtkMTimeType TimesStamp = 0;
  const void* TimesTake = nullptr;

  vtkMocapSkeleton(const vtkMocapSkeleton&) = delete;
  void operator=(const vtkMocapSkeleton&) = delete;
};

#endif
