#include "vtkMocapIndexTable.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <limits>
#include <string>

vtkStandardNewMacro(vtkMocapIndexTable);

int vtkMocapIndexTable::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMocapIndexTable::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* index = vtkImageData::GetData(inputVector[0]);
  vtkTable* table = vtkTable::GetData(outputVector);
  if (!index)
  {
    vtkErrorMacro("no input index");
    return 0;
  }
  vtkFieldData* fd = index->GetFieldData();
  std::string valueName = "Angle";
  if (auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ValueArray")))
  {
    if (name->GetNumberOfValues() > 0)
    {
      valueName = name->GetValue(0);
    }
  }
  vtkDataArray* values = index->GetPointData()->GetArray(valueName.c_str());
  int dims[3];
  index->GetDimensions(dims);
  const vtkIdType frames = dims[0], rows = dims[1];
  if (!values || values->GetNumberOfComponents() != 1 ||
    values->GetNumberOfTuples() != frames * rows || dims[2] != 1)
  {
    vtkErrorMacro("the input is not a motion index: no one-component point array '"
      << valueName << "' of " << dims[0] << " x " << dims[1] << " values");
    return 0;
  }
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("RowNames"));
  double origin[3], spacing[3];
  index->GetOrigin(origin);
  index->GetSpacing(spacing);
  vtkNew<vtkDoubleArray> time;
  time->SetName("time");
  time->SetNumberOfValues(frames);
  for (vtkIdType f = 0; f < frames; ++f)
  {
    time->SetValue(f, origin[0] + static_cast<double>(f) * spacing[0]);
  }
  table->AddColumn(time);
  for (vtkIdType r = 0; r < rows; ++r)
  {
    vtkNew<vtkDoubleArray> column;
    std::string name = names && r < names->GetNumberOfValues() ? names->GetValue(r) : "";
    column->SetName((name.empty() ? "row " + std::to_string(r) : name).c_str());
    column->SetNumberOfValues(frames);
    for (vtkIdType f = 0; f < frames; ++f)
    {
      column->SetValue(f, values->GetComponent(r * frames + f, 0));
    }
    table->AddColumn(column);
  }
  return 1;
}

void vtkMocapIndexTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
