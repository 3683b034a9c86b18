// A complete figure of a take in one render window: a title, the motion index strip, its
// velocity and acceleration strips, key poses and an angle plot, each part optional, laid out
// top to bottom. Used by mocap-figure (one figure, or a video frame) and its tests.
#ifndef MocapFigure_h
#define MocapFigure_h

#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkTable;

namespace mocap
{
namespace figure
{
struct Options
{
  int Width = 1600;
  int Height = 900;
  /// Text sizes are given at 96 DPI and scaled by Dpi / 96.
  double Dpi = 96.0;
  /// Any of index, velocity, acceleration, poses, angles; in this order on the page.
  std::vector<std::string> Parts = { "index", "velocity", "acceleration", "poses", "angles" };
  int Poses = 6;
  /// Explicit pose times (seconds); empty: the key frames of the index plus both ends.
  std::vector<double> PoseTimes;
  /// 0 auto, 1 front, 2 side, 3 top.
  int Camera = 0;
  std::string Rows;
  std::string BodyMapFile;
  int PlaneNormal = 0;
  /// Charts only (for SVG and PDF): no 3-D poses.
  bool ChartsOnly = false;
};

/// The parts a figure can have, for help texts and checks.
const std::vector<std::string>& PartNames();

/**
 * The take to draw as a skeleton: `take` itself when it has bones (a `JointParents` entry that
 * is a joint); for a marker or sensor take, the body model's 15 joints with their bones
 * (vtkMocapBodyJoints with the body map of `bodyMapFile`, "" for the built-in choice) when a
 * map recognises it, and then `note` says so (and which joints BridgeMissingJoints spans);
 * otherwise `take` (its points without bones).
 */
/**
 * A body model's take in which some joints are never seen (a marker set with no knee
 * markers): each joint whose parent is never seen is hung on its nearest seen ancestor, so
 * that the hip and the foot are joined by a straight bone instead of nothing. Changes
 * `joints`' JointParents; returns "" or a sentence naming the joints bridged.
 */
std::string BridgeMissingJoints(vtkPolyData* joints);

vtkSmartPointer<vtkPolyData> SkeletonTake(
  vtkPolyData* take, const std::string& bodyMapFile, std::string& note);

class Figure
{
public:
  /**
   * A figure in `window` (off-screen, reused: its OpenGL context and compiled shaders serve
   * every figure drawn in it one after the other), or in a window of its own when null. The
   * figure adds its renderers to the window and removes them when it is destroyed.
   */
  explicit Figure(vtkRenderWindow* window = nullptr);
  ~Figure();
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  /**
   * Build the figure of `take` (titled with `title`) in an off-screen window. Returns "" or
   * the reason nothing could be drawn. Parts that cannot be made (no body map matches the
   * take for the index) are left out and listed in Notes().
   */
  std::string Build(vtkPolyData* take, const std::string& title, const Options& options);

  vtkRenderWindow* Window();
  const std::vector<std::string>& Notes() const;

  /// The motion index made by Build (nullptr when it could not be made).
  vtkImageData* Index();

  /// Move the cursor of every strip and plot to `t` (seconds); NaN hides it.
  void SetCursor(double t);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace figure
} // namespace mocap

#endif
