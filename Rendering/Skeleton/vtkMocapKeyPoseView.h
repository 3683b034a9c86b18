/**
 * @class   vtkMocapKeyPoseView
 * @brief   Poses of a take at chosen times laid side by side like a film strip, each in its
 *          own viewport with its time, all seen from one camera preset at one scale.
 *
 * Input: SetTake (a take, see vtkMocapTake); the times by AddTime, or from the key frames of
 * the motion index (SetTimesFromKeyFrames with vtkMocapKeyFrames' table). Optionally a
 * Reference take drawn as a grey ghost under each pose (e.g. the original under a filled gap,
 * as in the paper's figure 9).
 *
 * Build(window, viewport) adds one renderer per pose inside `viewport` (x0, y0, x1, y1 in
 * normalised window coordinates) with a vtkMocapSkeletonView, the ground, and a label
 * "t = 1.25 s"; call it again after changing settings (it removes what it added before).
 *
 * Settings:
 * - CameraPreset (default Auto), found for the first pose and used for all (each centred on its
 *   pose, one scale): Auto looks across the main direction of motion of the take's
 *   first joint (the root), from the body's right; when the root moves less than half the
 *   body's height, from the front right (half way between Front and Side). Front, Side (from
 *   the right), Top (front up). The scale is the body's height, enlarged when a pose is wider
 *   (or taller) than its panel shows, so every pose is whole.
 * - Background (default white).
 * - LabelFontSize (pixels, default 16).
 */
#ifndef vtkMocapKeyPoseView_h
#define vtkMocapKeyPoseView_h

#include "MocapVTKRenderingSkeletonModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr

class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTable;

class MOCAPVTKRENDERINGSKELETON_EXPORT vtkMocapKeyPoseView : public vtkObject
{
public:
  static vtkMocapKeyPoseView* New();
  vtkTypeMacro(vtkMocapKeyPoseView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CameraPresets
  {
    Auto = 0,
    Front = 1,
    Side = 2,
    Top = 3
  };

  void SetTake(vtkPolyData* take);
  void SetReference(vtkPolyData* reference);

  ///@{
  /// The times of the poses, in seconds.
  void AddTime(double t);
  void RemoveAllTimes();
  int GetNumberOfTimes() const;
  double GetTime(int i) const;
  ///@}

  /**
   * Use up to `count` of the key frames in `keyFrames` (a table with a `Time` column), spread
   * evenly over the list, plus the first and last frames the body is seen in when `withEnds`
   * (the first and last frames with at least half as many present joints as the frame with
   * the most; key frames outside them are dropped). Times closer than an eighth of an even
   * spacing are merged, and the list is filled up to `count` at the middles of its widest gaps.
   */
  void SetTimesFromKeyFrames(vtkTable* keyFrames, int count, bool withEnds);

  ///@{
  vtkSetClampMacro(CameraPreset, int, Auto, Top);
  vtkGetMacro(CameraPreset, int);
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  vtkSetClampMacro(LabelFontSize, int, 4, 200);
  vtkGetMacro(LabelFontSize, int);
  ///@}

  /// Add the poses' renderers to `window` inside `viewport` (x0, y0, x1, y1).
  void Build(vtkRenderWindow* window, const double viewport[4]);
  /// Remove what Build added.
  void Clear();
  /// The renderer of pose i after Build (nullptr when out of range).
  vtkRenderer* GetRenderer(int i);

protected:
  vtkMocapKeyPoseView();
  ~vtkMocapKeyPoseView() override;

  int CameraPreset = Auto;
  double Background[3] = { 1.0, 1.0, 1.0 };
  int LabelFontSize = 16;

private:
  vtkMocapKeyPoseView(const vtkMocapKeyPoseView&) = delete;
  void operator=(const vtkMocapKeyPoseView&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
