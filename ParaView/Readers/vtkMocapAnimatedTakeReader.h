/**
 * @class   vtkMocapAnimatedTakeReader
 * @brief   A take reader followed by vtkMocapSkeleton, as one ParaView reader: the take animates.
 *
 * ParaView opens a file with one reader proxy and animates what publishes `TIME_STEPS`. A
 * MocapVTK reader yields the whole take at once (no time steps); vtkMocapSkeleton turns a take
 * into the skeleton at the requested time and publishes the take's frame times. This class
 * runs the two in a row, so that File > Open gives a take that plays.
 *
 * Settings (set by the plugin's server-manager XML, one sub-proxy each, whose properties the
 * reader proxy exposes):
 * - Reader: the MocapVTK reader (any vtkAlgorithm whose output port 0 is a take; none by
 *   default). Its output port 1, when it has one (C3D, HDF5: the analog channels), is output
 *   port 2 here.
 * - Skeleton: the take-at-a-time filter (a vtkMocapSkeleton; none by default).
 * - BodyJoints: a take filter that gives a take without bones a skeleton (a
 *   vtkMocapBodyJoints; none by default), and UseBodyJoints (default true). When both are set
 *   and the Reader's take has no bones (every `JointParents` entry < 0: markers, sensors),
 *   the Skeleton shows BodyJoints' output if that succeeds (a body map recognises the take);
 *   otherwise (no map fits) the Skeleton shows the take itself, silently.
 *
 * Output:
 * - port 0: the skeleton at `UPDATE_TIME_STEP` (the Skeleton's output), with `TIME_STEPS` and
 *   `TIME_RANGE` published in RequestInformation;
 * - port 1: the whole take, as the Reader gives it (input for the whole-take filters; a marker
 *   take keeps its markers here);
 * - port 2: the Reader's output port 1 (a vtkTable of analog channels) when it has one,
 *   otherwise an empty table.
 *
 * When only the time changes, only the Skeleton re-executes; the Reader reads the file once.
 * The Reader's errors (naming the file and the problem) pass through, and then every output is
 * empty and the request fails.
 */
#ifndef vtkMocapAnimatedTakeReader_h
#define vtkMocapAnimatedTakeReader_h

#include "MocapVTKParaViewReadersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MOCAPVTKPARAVIEWREADERS_EXPORT vtkMocapAnimatedTakeReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMocapAnimatedTakeReader* New();
  vtkTypeMacro(vtkMocapAnimatedTakeReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The take reader (output port 0 a take; port 1, if any, a table).
  void SetReader(vtkAlgorithm* reader);
  vtkGetObjectMacro(Reader, vtkAlgorithm);
  ///@}

  ///@{
  /// The take-at-a-time filter (vtkMocapSkeleton); its input is the Reader's take.
  void SetSkeleton(vtkAlgorithm* skeleton);
  vtkGetObjectMacro(Skeleton, vtkAlgorithm);
  ///@}

  ///@{
  /// The bones of a take without bones (vtkMocapBodyJoints) and whether to use it.
  void SetBodyJoints(vtkAlgorithm* bodyJoints);
  vtkGetObjectMacro(BodyJoints, vtkAlgorithm);
  vtkSetMacro(UseBodyJoints, bool);
  vtkGetMacro(UseBodyJoints, bool);
  vtkBooleanMacro(UseBodyJoints, bool);
  ///@}

  /// Whether the Skeleton shows BodyJoints' output (after RequestInformation).
  vtkGetMacro(ShowsBodyJoints, bool);

  /// Includes the Reader's and the Skeleton's modification times, so that changing one of
  /// their settings re-executes this reader.
  vtkMTimeType GetMTime() override;

protected:
  vtkMocapAnimatedTakeReader();
  ~vtkMocapAnimatedTakeReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Connects the Skeleton's input to the Reader's take.
  void Connect();

  vtkAlgorithm* Reader = nullptr;
  vtkAlgorithm* Skeleton = nullptr;
  vtkAlgorithm* BodyJoints = nullptr;
  bool UseBodyJoints = true;
  bool ShowsBodyJoints = false;

private:
  vtkMocapAnimatedTakeReader(const vtkMocapAnimatedTakeReader&) = delete;
  void operator=(const vtkMocapAnimatedTakeReader&) = delete;
};

#endif
