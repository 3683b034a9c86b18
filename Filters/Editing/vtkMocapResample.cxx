#include "vtkMocapResample.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMocapResample);

vtkMocapResample::vtkMocapResample() = default;

void vtkMocapResample::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FrameRate: " << this->FrameRate << "\n";
}

int vtkMocapResample::RequestInformation(vtkInformation* request,
                                         vtkInformationVector** inputVector,
                                         vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  mocap::edit::TakeInfo info;
  if (this->FrameRate > 0 && mocap::edit::GetInputInfo(inputVector[0], info))
  {
    info.Frames = mocap::edit::ResampledCount(info.Frames, info.Rate, this->FrameRate);
    info.Rate = this->FrameRate;
    mocap::edit::SetOutputInfo(outputVector, info);
  }
  else
  {
    mocap::edit::ClearOutputInfo(outputVector);
  }
  return 1;
}

bool vtkMocapResample::Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
                            mocap::edit::EditReport& report, std::string& error)
{
  if (!(this->FrameRate > 0))
  {
    error = "no FrameRate set (the new frame rate in Hz)";
    return false;
  }
  return mocap::edit::ResampleTake(inputs[0], this->FrameRate, output, report, error);
}
