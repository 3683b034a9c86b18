#include "vtkMocapConcatenateTakes.h"

#include "MocapEditInformation.h"
#include "MocapTakeSplice.h"
#include "vtkMocapTake.h"

#include "vtkObjectFactory.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkMocapConcatenateTakes);

vtkMocapConcatenateTakes::vtkMocapConcatenateTakes()
  : vtkMocapEditFilter(2)
{
}

void vtkMocapConcatenateTakes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Align: " << this->Align << "\n";
}

void vtkMocapConcatenateTakes::SetSecondAnalogData(vtkTable* table)
{
  this->SetInputDataInternal(3, table);
}

int vtkMocapConcatenateTakes::RequestInformation(vtkInformation* request,
                                                 vtkInformationVector** inputVector,
                                                 vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  mocap::edit::TakeInfo info, second;
  if (mocap::edit::GetInputInfo(inputVector[0], info) &&
      mocap::edit::GetInputInfo(inputVector[1], second))
  {
    info.Frames += mocap::edit::ResampledCount(second.Frames, second.Rate, info.Rate);
    mocap::edit::SetOutputInfo(outputVector, info);
  }
  else
  {
    mocap::edit::ClearOutputInfo(outputVector);
  }
  return 1;
}

bool vtkMocapConcatenateTakes::Edit(const std::vector<mocap::edit::Clip>& inputs,
                                    mocap::edit::Clip& output, mocap::edit::EditReport& report,
                                    std::string& error)
{
  mocap::edit::EditSettings settings;
  settings.BlendFrames = this->BlendFrames;
  settings.Align = this->Align;
  return mocap::edit::InsertTake(inputs[0], inputs[1],
                                 vtkMocapTake::GetNumberOfFrames(inputs[0].Take), settings, output,
                                 report, error);
}
