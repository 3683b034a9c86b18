#include "vtkMocapRemoveFrames.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMocapRemoveFrames);

vtkMocapRemoveFrames::vtkMocapRemoveFrames() = default;

void vtkMocapRemoveFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Begin: " << this->Begin << "\n";
  os << indent << "End: " << this->End << "\n";
  os << indent << "RangeInSeconds: " << this->RangeInSeconds << "\n";
  os << indent << "Align: " << this->Align << "\n";
}

int vtkMocapRemoveFrames::RequestInformation(vtkInformation* request,
                                             vtkInformationVector** inputVector,
                                             vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  mocap::edit::TakeInfo info;
  mocap::edit::FrameRange r;
  if (mocap::edit::GetInputInfo(inputVector[0], info) &&
      mocap::edit::RangeOf(info, this->Begin, this->End, this->RangeInSeconds, r) &&
      r.Count() < info.Frames)
  {
    if (r.Begin == 0)
    {
      info.Start += r.End / info.Rate;
    }
    info.Frames -= r.Count();
    mocap::edit::SetOutputInfo(outputVector, info);
  }
  else
  {
    mocap::edit::ClearOutputInfo(outputVector);
  }
  return 1;
}

bool vtkMocapRemoveFrames::Edit(const std::vector<mocap::edit::Clip>& inputs,
                                mocap::edit::Clip& output, mocap::edit::EditReport& report,
                                std::string& error)
{
  mocap::edit::FrameRange r;
  mocap::edit::EditSettings settings;
  settings.BlendFrames = this->BlendFrames;
  settings.Align = this->Align;
  return mocap::edit::RangeOfTake(inputs[0].Take, this->Begin, this->End, this->RangeInSeconds, r,
                                  error) &&
    mocap::edit::RemoveFrames(inputs[0], r, settings, output, report, error);
}
