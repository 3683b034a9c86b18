#include "MocapEditInformation.h"

#include "vtkMocapTake.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"

namespace mocap
{
namespace edit
{
bool GetInputInfo(vtkInformationVector* input, TakeInfo& info)
{
  vtkInformation* i = input ? input->GetInformationObject(0) : nullptr;
  vtkIdType frames = 0;
  if (!i || !vtkMocapTake::GetTakeInformation(i, frames, info.Joints, info.Rate, info.Start) ||
      !(info.Rate > 0))
  {
    return false;
  }
  info.Frames = frames;
  return true;
}

void SetOutputInfo(vtkInformationVector* output, const TakeInfo& info)
{
  vtkMocapTake::SetTakeInformation(output->GetInformationObject(0),
                                   static_cast<vtkIdType>(info.Frames), info.Joints, info.Rate,
                                   info.Start);
}

void ClearOutputInfo(vtkInformationVector* output)
{
  vtkMocapTake::RemoveTakeInformation(output->GetInformationObject(0));
}

bool RangeOf(const TakeInfo& info, double begin, double end, bool seconds, FrameRange& range,
             std::string& error)
{
  FramePosition a{ begin, seconds }, b{ end, seconds };
  if (end < 0)
  {
    b = FramePosition{ static_cast<double>(info.Frames), false };
  }
  if (begin < 0)
  {
    error = "the range begins at a negative " + std::string(seconds ? "time" : "frame");
    return false;
  }
  return ResolveRange(a, b, info.Frames, info.Start, info.Rate, range, error);
}

bool RangeOfTake(vtkPolyData* take, double begin, double end, bool seconds, FrameRange& range,
                 std::string& error)
{
  TakeInfo info;
  info.Frames = vtkMocapTake::GetNumberOfFrames(take);
  info.Rate = vtkMocapTake::GetFrameRate(take);
  info.Start = vtkMocapTake::GetStartTime(take);
  return RangeOf(info, begin, end, seconds, range, error);
}

bool InsertionOf(const TakeInfo& info, double at, bool seconds, long long& frame)
{
  std::string ignored;
  if (at < 0)
  {
    frame = info.Frames;
    return true;
  }
  return ResolveInsertion(FramePosition{ at, seconds }, info.Frames, info.Start, info.Rate, frame,
                          ignored);
}

bool InsertionOfTake(vtkPolyData* take, double at, bool seconds, long long& frame,
                     std::string& error)
{
  const long long frames = vtkMocapTake::GetNumberOfFrames(take);
  if (at < 0)
  {
    frame = frames;
    return true;
  }
  return ResolveInsertion(FramePosition{ at, seconds }, frames, vtkMocapTake::GetStartTime(take),
                          vtkMocapTake::GetFrameRate(take), frame, error);
}
} // namespace edit
} // namespace mocap
