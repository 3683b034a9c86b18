/**
 * @class   vtkMocapJointLimits
 * @brief   Brings joints outside their range of motion back to the nearest limit.
 *
 * What goes in: a skeleton take with orientations (e.g. BVH). What comes out: port 0, the take
 * with every joint angle (vtkMocapJointAngles' definitions) inside its range: a joint outside
 * is brought to the limit by one rotation of its distal segment and everything below it
 * (positions and orientations) about the joint's centre, so segment lengths are kept; the
 * moved samples get Valid 2 and field data `ClampedSamples` counts them. Port 1, a vtkTable
 * with one row per clamped angle: `frame`, `joint`, `angle` (flexion, abduction, rotation),
 * `value` and `limit` (degrees), `degrees` (how far it was outside) and `rotation` (the angle
 * of the correcting rotation). Take order: hips and shoulders, then knees and elbows, then
 * ankles, each from the already corrected pose.
 *
 * Settings: LimitsFile "" (the default table of AAOS normal values, listed with its sources in
 * Documentation/JointAngles.md); a JSON file of overrides applied on top of it (keys
 * "<Joint>.<angle>" or "Knee.flexion" for both sides, values [min, max] in degrees or null).
 */
#ifndef vtkMocapJointLimits_h
#define vtkMocapJointLimits_h

#include "MocapVTKFiltersKinematicsModule.h" // for export macro
#include "vtkMocapTakeFilter.h"

#include <string> // for std::string

class vtkTable;

class MOCAPVTKFILTERSKINEMATICS_EXPORT vtkMocapJointLimits : public vtkMocapTakeFilter
{
public:
  static vtkMocapJointLimits* New();
  vtkTypeMacro(vtkMocapJointLimits, vtkMocapTakeFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(LimitsFile);
  vtkGetCharFromStdStringMacro(LimitsFile);

  /// The clamp report (output port 1).
  vtkTable* GetReport();

protected:
  vtkMocapJointLimits();
  ~vtkMocapJointLimits() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestTake(vtkPolyData* input, const mocap::TakeView& view, vtkPolyData* output,
                  vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  std::string LimitsFile;

private:
  vtkMocapJointLimits(const vtkMocapJointLimits&) = delete;
  void operator=(const vtkMocapJointLimits&) = delete;
};

#endif
