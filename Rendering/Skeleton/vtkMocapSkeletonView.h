/**
 * @class   vtkMocapSkeletonView
 * @brief   Draws a skeleton at one time (vtkMocapSkeleton's output) in a renderer: joints as
 *          spheres, bones as tubes, left / right / centre in three colours, filled samples in
 *          a fourth, the head with a nose that points where the body faces, a ground grid.
 *
 * Input: SetSkeleton(vtkPolyData*) with the arrays vtkMocapSkeleton makes (`Valid`, `Side`,
 * `Head`, field data `UpAxis`). Call Update() after the skeleton changed (e.g. a new time);
 * AddToRenderer() once. Missing joints (Valid 0) and their bones are not drawn.
 *
 * Colours (defaults chosen to be told apart by colour-blind readers too): left orange
 * (0.90, 0.38, 0), right blue (0, 0.45, 0.74), centre grey (0.45, 0.45, 0.45), filled samples
 * (Valid 2) magenta (0.85, 0, 0.85) and drawn 30 % larger; a bone is filled when either end is,
 * and otherwise takes its child joint's side. The nose is a dark cone at the head along the
 * facing direction (left-to-right vector x up); there is none when one side has no joints.
 *
 * Settings:
 * - JointRadius, BoneRadius (length units; default 0 = 1.6 % and 0.8 % of the body's height,
 *   from FitToTake or else from the current skeleton; 1 % for markers without bones).
 * - Opacity (default 1): e.g. 0.3 for a ghost of the original under a filled pose.
 * - Ghost (default false): draw everything in GhostColour (light grey) instead of sides.
 * - GroundVisibility (default true): a grid on the floor (the lowest point of the take along
 *   the up axis, from FitToTake; else of the skeleton), its lines at a round step.
 * - SphereResolution (default 16): segments around a joint's sphere (and 3/4 as many from pole
 *   to pole); TubeSides (default 12): sides of a bone's tube. Fewer draw faster with software
 *   OpenGL (the editor scrubs with 10 and 8; a joint is then about a dozen pixels wide).
 */
#ifndef vtkMocapSkeletonView_h
#define vtkMocapSkeletonView_h

#include "MocapVTKRenderingSkeletonModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr

class vtkPolyData;
class vtkRenderer;

class MOCAPVTKRENDERINGSKELETON_EXPORT vtkMocapSkeletonView : public vtkObject
{
public:
  static vtkMocapSkeletonView* New();
  vtkTypeMacro(vtkMocapSkeletonView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The skeleton to draw (not copied; call Update() after it changes).
  void SetSkeleton(vtkPolyData* skeleton);
  vtkPolyData* GetSkeleton();

  /**
   * Size the joints and the ground from a whole take: the body's height is the take's spread
   * along the up axis, the floor its lowest present sample, the grid its horizontal extent.
   */
  void FitToTake(vtkPolyData* take);

  /// Rebuild the geometry from the skeleton.
  void Update();

  /// Add (or remove) the view's actors.
  void AddToRenderer(vtkRenderer* renderer);
  void RemoveFromRenderer(vtkRenderer* renderer);

  ///@{
  vtkSetClampMacro(JointRadius, double, 0.0, 1e12);
  vtkGetMacro(JointRadius, double);
  vtkSetClampMacro(BoneRadius, double, 0.0, 1e12);
  vtkGetMacro(BoneRadius, double);
  vtkSetClampMacro(Opacity, double, 0.0, 1.0);
  vtkGetMacro(Opacity, double);
  vtkSetMacro(Ghost, bool);
  vtkGetMacro(Ghost, bool);
  vtkSetMacro(GroundVisibility, bool);
  vtkGetMacro(GroundVisibility, bool);
  vtkSetClampMacro(SphereResolution, int, 4, 64);
  vtkGetMacro(SphereResolution, int);
  vtkSetClampMacro(TubeSides, int, 3, 64);
  vtkGetMacro(TubeSides, int);
  vtkSetVector3Macro(LeftColour, double);
  vtkGetVector3Macro(LeftColour, double);
  vtkSetVector3Macro(RightColour, double);
  vtkGetVector3Macro(RightColour, double);
  vtkSetVector3Macro(CentreColour, double);
  vtkGetVector3Macro(CentreColour, double);
  vtkSetVector3Macro(FilledColour, double);
  vtkGetVector3Macro(FilledColour, double);
  vtkSetVector3Macro(GhostColour, double);
  vtkGetVector3Macro(GhostColour, double);
  ///@}

  /**
   * Point `renderer`'s camera at the skeleton from a preset (mocap::scene::CameraPreset: 0 Auto,
   * 1 Front, 2 Side, 3 Top) with a parallel projection that fits the body (`zoom` > 1 closer).
   * Auto needs the whole take for the main direction of motion (its first joint's path); with
   * `take` null it falls back to the side view.
   */
  void PlaceCamera(vtkRenderer* renderer, int preset, vtkPolyData* take, double zoom = 1.0);

  /// The up vector used (from the skeleton's UpAxis), the facing direction found by the last
  /// Update (false when none), the body height and the floor height along up.
  void GetUp(double up[3]) const;
  bool GetFacing(double facing[3]) const;
  double GetBodyHeight() const;
  double GetFloor() const;

protected:
  vtkMocapSkeletonView();
  ~vtkMocapSkeletonView() override;

  double JointRadius = 0.0;
  double BoneRadius = 0.0;
  double Opacity = 1.0;
  bool Ghost = false;
  bool GroundVisibility = true;
  int SphereResolution = 16;
  int TubeSides = 12;
  double LeftColour[3] = { 0.90, 0.38, 0.0 };
  double RightColour[3] = { 0.0, 0.45, 0.74 };
  double CentreColour[3] = { 0.45, 0.45, 0.45 };
  double FilledColour[3] = { 0.85, 0.0, 0.85 };
  double GhostColour[3] = { 0.72, 0.72, 0.72 };

private:
  vtkMocapSkeletonView(const vtkMocapSkeletonView&) = delete;
  void operator=(const vtkMocapSkeletonView&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
