#include "vtkMocapTakeFilter.h"

#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

vtkMocapTakeFilter::vtkMocapTakeFilter() = default;
vtkMocapTakeFilter::~vtkMocapTakeFilter() = default;

void vtkMocapTakeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

void vtkMocapTakeFilter::CopyForWriting(vtkPolyData* input, vtkPolyData* output)
{
  // A copy of the same array type: vtkPoints::DeepCopy would convert into the new points'
  // default float array, and a take's points are double.
  auto copyOf = [](vtkDataArray* array) {
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(array->NewInstance());
    copy->DeepCopy(array);
    return copy;
  };
  output->ShallowCopy(input);
  if (input->GetPoints())
  {
    vtkNew<vtkPoints> points;
    points->SetData(copyOf(input->GetPoints()->GetData()));
    output->SetPoints(points);
  }
  for (const char* name : { mocap::arrays::Valid, mocap::arrays::Orientation })
  {
    if (vtkDataArray* array = input->GetPointData()->GetArray(name))
    {
      // AddArray replaces the shared array of the same name in the output's own point data.
      output->GetPointData()->AddArray(copyOf(array));
    }
  }
}

int vtkMocapTakeFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTake::CopyTakeInformation(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

int vtkMocapTakeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("input is not a take: expected a vtkPolyData");
    return 0;
  }
  mocap::TakeView view;
  std::string error;
  if (!view.Bind(input, error))
  {
    vtkErrorMacro("input is not a take: " << error);
    return 0;
  }
  if (!this->RequestTake(input, view, output, inputVector, outputVector))
  {
    output->Initialize();
    return 0;
  }
  return 1;
}
