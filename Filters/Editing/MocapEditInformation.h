// Pipeline-information helpers of the edit filters: the take keys of an input, a range or an
// insertion point resolved against them (or against a take), the keys set on the output.
#ifndef MocapEditInformation_h
#define MocapEditInformation_h

#include "MocapEditKernels.h"

#include <string>

class vtkInformationVector;
class vtkPolyData;

namespace mocap
{
namespace edit
{
struct TakeInfo
{
  long long Frames = 0;
  int Joints = 0;
  double Rate = 0.0;
  double Start = 0.0;
};

/// The take keys of the first connection of `input`; false when they are not all there.
bool GetInputInfo(vtkInformationVector* input, TakeInfo& info);
void SetOutputInfo(vtkInformationVector* output, const TakeInfo& info);
void ClearOutputInfo(vtkInformationVector* output);

/// [begin, end) (end < 0: the take's end) as frames; false when it is not a range of the take.
bool RangeOf(const TakeInfo& info, double begin, double end, bool seconds, FrameRange& range,
             std::string& error);
inline bool RangeOf(const TakeInfo& info, double begin, double end, bool seconds, FrameRange& r)
{
  std::string ignored;
  return RangeOf(info, begin, end, seconds, r, ignored);
}
bool RangeOfTake(vtkPolyData* take, double begin, double end, bool seconds, FrameRange& range,
                 std::string& error);

/// An insertion point (negative: the end) as a frame 0..frames.
bool InsertionOf(const TakeInfo& info, double at, bool seconds, long long& frame);
bool InsertionOfTake(vtkPolyData* take, double at, bool seconds, long long& frame,
                     std::string& error);
} // namespace edit
} // namespace mocap

#endif
