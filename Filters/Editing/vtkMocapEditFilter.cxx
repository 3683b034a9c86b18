#include "vtkMocapEditFilter.h"

#include "MocapTakeSplice.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

vtkMocapEditFilter::vtkMocapEditFilter(int takes)
  : NumberOfTakes(takes)
{
  this->SetNumberOfInputPorts(2 * takes);
  this->SetNumberOfOutputPorts(2);
}

vtkMocapEditFilter::~vtkMocapEditFilter() = default;

void vtkMocapEditFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlendFrames: " << this->BlendFrames << "\n";
}

void vtkMocapEditFilter::SetAnalogInputData(vtkTable* table)
{
  this->SetInputDataInternal(this->NumberOfTakes, table);
}

void vtkMocapEditFilter::SetAnalogInputConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(this->NumberOfTakes, output);
}

vtkTable* vtkMocapEditFilter::GetAnalogOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkMocapEditFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port < this->NumberOfTakes)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMocapEditFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkMocapEditFilter::RequestTake(vtkPolyData*, const mocap::TakeView&, vtkPolyData* output,
                                    vtkInformationVector** inputVector,
                                    vtkInformationVector* outputVector)
{
  std::vector<mocap::edit::Clip> inputs(static_cast<std::size_t>(this->NumberOfTakes));
  for (int i = 0; i < this->NumberOfTakes; ++i)
  {
    inputs[i].Take = vtkPolyData::GetData(inputVector[i], 0);
    if (!inputs[i].Take)
    {
      vtkErrorMacro(<< "input " << i << " has no take");
      return 0;
    }
    vtkTable* analog = vtkTable::GetData(inputVector[this->NumberOfTakes + i], 0);
    if (analog && analog->GetNumberOfColumns() > 0)
    {
      inputs[i].Analog = analog;
    }
  }
  mocap::edit::Clip result;
  mocap::edit::EditReport report;
  std::string error;
  vtkTable* analogOut = vtkTable::GetData(outputVector, 1);
  if (analogOut)
  {
    analogOut->Initialize();
  }
  if (!this->Edit(inputs, result, report, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  for (const std::string& note : report.Notes)
  {
    vtkWarningMacro(<< note);
  }
  output->ShallowCopy(result.Take);
  if (analogOut && result.Analog)
  {
    analogOut->ShallowCopy(result.Analog);
  }
  return 1;
}
