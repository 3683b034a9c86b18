#include "vtkMocapFrameRangeFilter.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"

vtkMocapFrameRangeFilter::vtkMocapFrameRangeFilter() = default;

vtkMocapFrameRangeFilter::~vtkMocapFrameRangeFilter() = default;

void vtkMocapFrameRangeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Begin: " << this->Begin << "\n";
  os << indent << "End: " << this->End << "\n";
  os << indent << "RangeInSeconds: " << this->RangeInSeconds << "\n";
}

int vtkMocapFrameRangeFilter::RequestInformation(vtkInformation* request,
                                                 vtkInformationVector** inputVector,
                                                 vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  mocap::edit::TakeInfo info;
  mocap::edit::FrameRange r;
  if (mocap::edit::GetInputInfo(inputVector[0], info) &&
      mocap::edit::RangeOf(info, this->Begin, this->End, this->RangeInSeconds, r) &&
      this->OutputInformation(r, info))
  {
    mocap::edit::SetOutputInfo(outputVector, info);
  }
  else
  {
    mocap::edit::ClearOutputInfo(outputVector);
  }
  return 1;
}

bool vtkMocapFrameRangeFilter::Edit(const std::vector<mocap::edit::Clip>& inputs,
                                    mocap::edit::Clip& output, mocap::edit::EditReport& report,
                                    std::string& error)
{
  mocap::edit::FrameRange r;
  return mocap::edit::RangeOfTake(inputs[0].Take, this->Begin, this->End, this->RangeInSeconds, r,
                                  error) &&
    this->EditRange(inputs[0], r, output, report, error);
}
