// The names of the arrays that make a vtkPolyData a take (see Documentation/TakeModel.md).
#ifndef MocapTakeArrays_h
#define MocapTakeArrays_h

namespace mocap
{
namespace arrays
{
// point data
constexpr const char* Orientation = "Orientation"; // 4 components, quaternion w, x, y, z
constexpr const char* Valid = "Valid";             // uint8: 0 missing, 1 measured, 2 filled
constexpr const char* Residual = "Residual";       // optional, e.g. from C3D
// field data
constexpr const char* JointNames = "JointNames";     // string, J
constexpr const char* JointParents = "JointParents"; // int, J, -1 for roots
constexpr const char* FrameRate = "FrameRate";       // double, 1 tuple, frames per second
constexpr const char* StartTime = "StartTime";       // double, 1 tuple, seconds
constexpr const char* Units = "Units";               // string, 1 value: length unit
constexpr const char* UpAxis = "UpAxis";             // string, 1 value: "X", "Y" or "Z"
constexpr const char* SourceFormat = "SourceFormat"; // string, 1 value, e.g. "BVH"
constexpr const char* SourceFile = "SourceFile";     // string, 1 value: the file it was read from
// optional per-frame field data (F tuples), where the file had them
constexpr const char* FrameTimes = "FrameTimes";     // double: each frame's own time, seconds
constexpr const char* FrameNumbers = "FrameNumbers"; // double: each frame's number in the file
} // namespace arrays

// Values of the Valid array.
enum SampleState : unsigned char
{
  Missing = 0,
  Measured = 1,
  Filled = 2
};
} // namespace mocap

#endif
