#include "vtkMocapInsertTake.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"
#include "vtkMocapTake.h"

#include "vtkObjectFactory.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkMocapInsertTake);

vtkMocapInsertTake::vtkMocapInsertTake()
  : vtkMocapEditFilter(2)
{
}

void vtkMocapInsertTake::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "At: " << this->At << "\n";
  os << indent << "AtInSeconds: " << this->AtInSeconds << "\n";
  os << indent << "Align: " << this->Align << "\n";
}

void vtkMocapInsertTake::SetClipAnalogData(vtkTable* table)
{
  this->SetInputDataInternal(3, table);
}

int vtkMocapInsertTake::RequestInformation(vtkInformation* request,
                                           vtkInformationVector** inputVector,
                                           vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  mocap::edit::TakeInfo info, clip;
  long long at = 0;
  if (mocap::edit::GetInputInfo(inputVector[0], info) &&
      mocap::edit::GetInputInfo(inputVector[1], clip) &&
      mocap::edit::InsertionOf(info, this->At, this->AtInSeconds, at))
  {
    info.Frames += mocap::edit::ResampledCount(clip.Frames, clip.Rate, info.Rate);
    mocap::edit::SetOutputInfo(outputVector, info);
  }
  else
  {
    mocap::edit::ClearOutputInfo(outputVector);
  }
  return 1;
}

bool vtkMocapInsertTake::Edit(const std::vector<mocap::edit::Clip>& inputs,
                              mocap::edit::Clip& output, mocap::edit::EditReport& report,
                              std::string& error)
{
  mocap::edit::EditSettings settings;
  settings.BlendFrames = this->BlendFrames;
  settings.Align = this->Align;
  long long at = 0;
  return mocap::edit::InsertionOfTake(inputs[0].Take, this->At, this->AtInSeconds, at, error) &&
    mocap::edit::InsertTake(inputs[0], inputs[1], at, settings, output, report, error);
}
