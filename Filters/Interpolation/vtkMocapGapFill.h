/**
 * @class   vtkMocapGapFill
 * @brief   Fills the gaps of a take: positions, orientations, segment lengths, Valid = 2.
 *
 * What goes in: a take (vtkPolyData, see vtkMocapTake). What comes out: port 0, the same take
 * with every gap it could fill filled (positions by the chosen method, orientations by
 * shortest-path slerp, segment lengths restored along `JointParents`, filled orientations
 * turned onto their bones) and those samples marked `Valid` 2; measured samples are unchanged
 * bit for bit. Port 1, a vtkTable with one row per gap: `Joint` (name), `JointIndex`, `First`
 * and `Last` (missing frames, 0-based), `Frames`, `Method` (the method used), `Filled` (0/1) and
 * `Note` (why it was skipped, or a fallback). Field data `FilledSamples` and `SkippedSamples`
 * are added to the take. Gaps at the start or end of the take, and gaps longer than MaxGap, are
 * skipped (Valid stays 0) and reported; a gap with fewer than two measured frames on a side is
 * filled linearly and reported so. Documentation/Interpolation.md has the formulas.
 *
 * Settings (defaults):
 * - Method: Auto (0), Bezier, Linear, CubicSpline, Pchip, Rigid, Pca (mocap::interp::Method).
 * - AlphaMode: Given (0), Auto (1, the default: one alpha per end, the Bezier's velocity
 *   there the least-squares match to the data's), Fit (2); Alpha 5 (used when AlphaMode is
 *   Given).
 * - MaxGap: 0 frames (no limit).
 * - RestoreSegmentLengths: on. CorrectOrientations: on.
 * - UseBodyMap: on. A sensor rig (a take without `JointParents` whose body map,
 *   vtkMocapBodyMap "auto" of Filters/Body, is "sensor-rig") gets its segments from the map:
 *   each role that is one sensor of the take, with a parent role (mocap::body::RoleParent)
 *   that is one sensor too, is a segment whose length is restored, and the orientation
 *   correction uses mocap::body::BoneAxis (e.g. the left hand sensor's +x lies along
 *   elbow -> hand). Marker takes get no segments (skin markers do not keep their distances).
 * - Frame-range mode (for editing seams): SetFrameRange(first, last) fills frames first..last
 *   of every joint from the frames around them, whatever their Valid, and touches no other
 *   gap; ClearFrameRange() (the default) fills the take's own gaps.
 * - Seed: 1 (of the hidden-stretch trials of Auto and alpha = fit).
 */
#ifndef vtkMocapGapFill_h
#define vtkMocapGapFill_h

#include "MocapVTKFiltersInterpolationModule.h" // for export macro
#include "vtkMocapTakeFilter.h"

class vtkTable;

class MOCAPVTKFILTERSINTERPOLATION_EXPORT vtkMocapGapFill : public vtkMocapTakeFilter
{
public:
  static vtkMocapGapFill* New();
  vtkTypeMacro(vtkMocapGapFill, vtkMocapTakeFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    Auto = 0,
    Bezier,
    Linear,
    CubicSpline,
    Pchip,
    Rigid,
    Pca
  };
  enum AlphaModeType
  {
    AlphaGiven = 0,
    AlphaAuto,
    AlphaFit
  };

  ///@{
  vtkSetClampMacro(Method, int, Auto, Pca);
  vtkGetMacro(Method, int);
  vtkSetClampMacro(AlphaMode, int, AlphaGiven, AlphaFit);
  vtkGetMacro(AlphaMode, int);
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  vtkSetClampMacro(MaxGap, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaxGap, vtkIdType);
  vtkSetMacro(RestoreSegmentLengths, bool);
  vtkGetMacro(RestoreSegmentLengths, bool);
  vtkBooleanMacro(RestoreSegmentLengths, bool);
  vtkSetMacro(CorrectOrientations, bool);
  vtkGetMacro(CorrectOrientations, bool);
  vtkBooleanMacro(CorrectOrientations, bool);
  vtkSetMacro(UseBodyMap, bool);
  vtkGetMacro(UseBodyMap, bool);
  vtkBooleanMacro(UseBodyMap, bool);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Frame-range mode: fill frames first..last (0-based, inclusive) of every joint.
   */
  void SetFrameRange(vtkIdType first, vtkIdType last);
  void ClearFrameRange() { this->SetFrameRange(-1, -1); }
  vtkGetVector2Macro(FrameRange, vtkIdType);
  ///@}

  /// The gap report (output port 1).
  vtkTable* GetReport();

protected:
  vtkMocapGapFill();
  ~vtkMocapGapFill() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestTake(vtkPolyData* input, const mocap::TakeView& view, vtkPolyData* output,
                  vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  int Method = Auto;
  int AlphaMode = AlphaAuto;
  double Alpha = 5.0;
  vtkIdType MaxGap = 0;
  bool RestoreSegmentLengths = true;
  bool CorrectOrientations = true;
  bool UseBodyMap = true;
  unsigned int Seed = 1;
  vtkIdType FrameRange[2] = { -1, -1 };

private:
  vtkMocapGapFill(const vtkMocapGapFill&) = delete;
  void operator=(const vtkMocapGapFill&) = delete;
};

#endif
