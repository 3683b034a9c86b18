// The data model of a motion index (Documentation/MotionIndex.md): the names of the arrays that
// make a vtkImageData a motion index, and the one Savitzky-Golay half width rule. Every index
// filter, the strip and mocap-index use these names; IndexView (MocapIndexView.h) checks them.
//
// An index is F x R x 1 points (x = frame, y = row), spacing (1/FrameRate, 1, 1), origin
// (StartTime, 0, 0).
#ifndef MocapIndexArrays_h
#define MocapIndexArrays_h

#include <cmath>

namespace mocap
{
namespace index
{
namespace arrays
{
// point data
constexpr const char* Colour = "Colour"; // 3 x uint8, the active scalars
constexpr const char* Angle = "Angle";   // double, degrees, NaN where missing (order 0)
constexpr const char* D = "D";           // double, the paper's stretched colour difference
constexpr const char* AngularVelocity = "AngularVelocity";         // double, degrees/s
constexpr const char* AngularAcceleration = "AngularAcceleration"; // double, degrees/s^2
// field data
constexpr const char* RowNames = "RowNames";               // string, R
constexpr const char* ValueArray = "ValueArray";           // string: the point array of values
constexpr const char* DerivativeOrder = "DerivativeOrder"; // double: 0 index, 1, 2
constexpr const char* DerivativeMode = "DerivativeMode";   // string: PaperColour or Physical
constexpr const char* ColourScale = "ColourScale";         // double: Physical full-red value
constexpr const char* SmoothingHalfWidth = "SmoothingHalfWidth"; // double: frames
constexpr const char* FrameRate = "FrameRate";                   // double: frames per second
constexpr const char* BodyMap = "BodyMap";                       // string: the map's name
constexpr const char* PlaneNormal = "PlaneNormal";               // string: X, Y or Z
constexpr const char* MissingRows = "MissingRows"; // string, the rows a partial body cannot give
constexpr const char* EventTimes = "EventTimes";   // double, the take's events (s), if any
constexpr const char* EventLabels = "EventLabels"; // string, their labels ("Foot Strike")
constexpr const char* EventContexts = "EventContexts"; // string, "Left", "Right", "General"
constexpr const char* FramesPerColumn = "FramesPerColumn"; // double, strips only
} // namespace arrays

/**
 * The Savitzky-Golay half width m (the window is 2m + 1 frames) for a window of `seconds` at
 * `frameRate`: m = round(seconds * frameRate / 2), at least 1 and at most 10000.
 */
inline int SavitzkyGolayHalfWidth(double seconds, double frameRate)
{
  const double m = std::round(seconds * frameRate / 2.0);
  return !(m >= 1.0) ? 1 : (m > 10000.0 ? 10000 : static_cast<int>(m));
}
} // namespace index
} // namespace mocap

#endif
