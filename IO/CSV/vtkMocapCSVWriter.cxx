#include "vtkMocapCSVWriter.h"

#include "MocapAtomicFile.h"
#include "MocapCSVTable.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMocapCSVWriter);

namespace
{
// A per-frame field array as doubles; empty when absent, of another length, or not finite.
std::vector<double> PerFrame(vtkFieldData* fd, const char* name, vtkIdType frames)
{
  auto* array = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  if (!array || array->GetNumberOfTuples() != frames || array->GetNumberOfComponents() != 1)
  {
    return {};
  }
  std::vector<double> values(static_cast<std::size_t>(frames));
  for (vtkIdType f = 0; f < frames; ++f)
  {
    values[static_cast<std::size_t>(f)] = array->GetTuple1(f);
    if (!std::isfinite(values[static_cast<std::size_t>(f)]))
    {
      return {};
    }
  }
  return values;
}
} // namespace

void vtkMocapCSVWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

int vtkMocapCSVWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkMocapCSVWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](unsigned long code, const std::string& message) {
    vtkErrorMacro(<< this->FileName << ": " << message);
    this->SetErrorCode(code);
  };
  if (this->FileName.empty())
  {
    fail(vtkErrorCode::NoFileNameError, "no FileName set");
    return;
  }
  mocap::TakeView take;
  std::string error;
  if (!take.Bind(vtkPolyData::SafeDownCast(this->GetInput()), error))
  {
    fail(vtkErrorCode::UnknownError, "input is not a take: " + error);
    return;
  }
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  vtkFieldData* fd = input->GetFieldData();
  mocap::csv::TableHeader header;
  header.Units = vtkMocapTake::GetUnits(input);
  header.UpAxis = vtkMocapTake::GetUpAxis(input);
  header.Positions = vtkMocapTake::GetFieldString(fd, "MeasuredQuantities") != "Orientation";
  const std::vector<double> times = PerFrame(fd, mocap::arrays::FrameTimes, take.Frames());
  const std::vector<double> numbers = PerFrame(fd, mocap::arrays::FrameNumbers, take.Frames());
  header.Times = times.empty() ? nullptr : times.data();
  header.FrameNumbers = numbers.empty() ? nullptr : numbers.data();
  const bool written = mocap::WriteStreamAtomically(
    this->FileName,
    [&](std::ostream& out, std::string&) { return mocap::csv::WriteTable(take, header, out); },
    error);
  if (!written)
  {
    fail(vtkErrorCode::CannotOpenFileError, error);
  }
}
