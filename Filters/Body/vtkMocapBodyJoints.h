/**
 * @class   vtkMocapBodyJoints
 * @brief   The body as a take: any recognised take becomes a take of the body model's 15 roles.
 *
 * A take filter (vtkMocapTakeFilter, Documentation/TakeFilters.md). What goes in: a take
 * (vtkPolyData, see vtkMocapTake) that a body map (vtkMocapBodyMap) can cast: a sensor rig, a
 * marker set, an OpenSense IMU take, a BVH skeleton.
 *
 * What comes out: a take of the same frames, rate, start time, units and up axis with 15
 * joints in the order of mocap::body::Role: Waist, Back, Head, RightShoulder, LeftShoulder,
 * RightElbow, LeftElbow, RightHand, LeftHand, RightHip, LeftHip, RightKnee, LeftKnee,
 * RightFoot, LeftFoot (JointNames are these names). `JointParents` make a skeleton rooted at
 * the Waist (mocap::body::RoleParent): Back and the hips on the Waist; Head and the shoulders
 * on the Back; elbow on shoulder, hand on elbow, knee on hip, foot on knee. Positions are the
 * joint centres the map gives (shoulders and hips derived, surface sensors moved to the joint
 * centres by their offsets, marker joint centres by the documented regressions and mid-points:
 * Documentation/BodyModel.md). `Valid` is 0 where a role cannot be computed (a role the take
 * lacks is 0 on every frame, its coordinates NaN), 1 where the role copies a measured sample as
 * it is, and 2 where the filter computed it. `Orientation` (w, x, y, z) holds the Waist and
 * Back sensor frames (x to the subject's left, y up, z forward in the neutral pose) and, for a
 * role that is one joint of an oriented take, that joint's orientation; NaN where none is
 * known. Field data `BodyMap` names the map used; `MissingRoles` lists the roles it lacks (one
 * warning names them too). No cells.
 *
 * Which sensor axis lies along which bone (for orientation correction):
 * mocap::body::BoneAxis in MocapBody.h. Segment lengths: the distance between a joint and its
 * parent in this take.
 *
 * Settings:
 * - BodyMap (default: a vtkMocapBodyMap with BuiltinName "auto").
 *
 * Errors: an input that is not a take, or a take from which no role can be computed.
 */
#ifndef vtkMocapBodyJoints_h
#define vtkMocapBodyJoints_h

#include "MocapVTKFiltersBodyModule.h" // for export macro
#include "vtkMocapTakeFilter.h"

class vtkMocapBodyMap;

class MOCAPVTKFILTERSBODY_EXPORT vtkMocapBodyJoints : public vtkMocapTakeFilter
{
public:
  static vtkMocapBodyJoints* New();
  vtkTypeMacro(vtkMocapBodyJoints, vtkMocapTakeFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The body map; null means the automatic built-in choice.
  void SetBodyMap(vtkMocapBodyMap* map);
  vtkGetObjectMacro(BodyMap, vtkMocapBodyMap);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkMocapBodyJoints();
  ~vtkMocapBodyJoints() override;

  /// The base's information keys, with NUMBER_OF_JOINTS 15 (the frames do not change).
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestTake(vtkPolyData* input, const mocap::TakeView& view, vtkPolyData* output,
    vtkInformationVector**, vtkInformationVector*) override;

  vtkMocapBodyMap* BodyMap = nullptr;

private:
  vtkMocapBodyJoints(const vtkMocapBodyJoints&) = delete;
  void operator=(const vtkMocapBodyJoints&) = delete;
};

#endif
