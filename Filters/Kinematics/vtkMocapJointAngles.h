/**
 * @class   vtkMocapJointAngles
 * @brief   Flexion, ab-adduction and axial rotation of hips, knees, ankles, shoulders, elbows.
 *
 * What goes in: a take. A skeleton with orientations (BVH) gives its segment frames through
 * its joints' orientations (the body map of Filters/Body finds which joint is which); a sensor
 * rig (the body map "sensor-rig") gives them through its sensors' orientations
 * (mocap::kinematics::SensorFrames: thigh = knee sensor, shank = foot sensor, upper arm = elbow
 * sensor, forearm = hand sensor; all three angles, no ankle); a Plug-in-Gait-style lower-body
 * marker take gives pelvis, thigh, shank and foot frames from its markers; any other take the
 * body model recognises (every built-in marker set, OpenSense IMUs) gives them through
 * vtkMocapBodyJoints' joint centres and waist and back frames (MocapBodySegmentFrames.h):
 * flexion and ab-adduction of hips, knees, shoulders and elbows, no axial rotation (NaN: two
 * points do not fix a segment's turn) and no ankle (the body's roles have no toe). What comes
 * out: a vtkTable, one row per frame: `frame`, `time`, then `<Joint>.flexion`,
 * `<Joint>.abduction`, `<Joint>.rotation` in degrees for LeftHip, RightHip, LeftKnee,
 * RightKnee, LeftAnkle, RightAnkle, LeftShoulder, RightShoulder, LeftElbow, RightElbow
 * (flexion, abduction and internal rotation positive; ankle flexion is dorsiflexion); NaN where
 * a joint cannot be computed. The angles follow the ISB joint coordinate systems (Wu et al.
 * 2002, 2005; Grood & Suntay 1983): Cardan sequence Z-X-Y of the distal segment in the proximal
 * one (Documentation/JointAngles.md).
 *
 * Settings: Source Auto (0, the default: skeleton or sensor rig if the take has orientations
 * and a body map fits, else markers, else the body model), Skeleton (1: skeleton or sensor
 * rig), Markers (2: markers, else the body model).
 */
#ifndef vtkMocapJointAngles_h
#define vtkMocapJointAngles_h

#include "MocapVTKFiltersKinematicsModule.h" // for export macro
#include "vtkTableAlgorithm.h"

class MOCAPVTKFILTERSKINEMATICS_EXPORT vtkMocapJointAngles : public vtkTableAlgorithm
{
public:
  static vtkMocapJointAngles* New();
  vtkTypeMacro(vtkMocapJointAngles, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SourceType
  {
    Auto = 0,
    Skeleton,
    Markers
  };
  vtkSetClampMacro(Source, int, Auto, Markers);
  vtkGetMacro(Source, int);

protected:
  vtkMocapJointAngles() = default;
  ~vtkMocapJointAngles() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Source = Auto;

private:
  vtkMocapJointAngles(const vtkMocapJointAngles&) = delete;
  void operator=(const vtkMocapJointAngles&) = delete;
};

#endif
