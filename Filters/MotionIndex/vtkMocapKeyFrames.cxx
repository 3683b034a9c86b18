#include "vtkMocapKeyFrames.h"

#include "MocapIndexView.h"

#include "MocapMotionIndexKernels.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <cmath>

vtkStandardNewMacro(vtkMocapKeyFrames);

vtkMocapKeyFrames::vtkMocapKeyFrames()
{
  this->SetNumberOfInputPorts(1);
}

void vtkMocapKeyFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumSpacing: " << this->MinimumSpacing << " s\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "MaximumNumberOfKeyFrames: " << this->MaximumNumberOfKeyFrames << "\n";
  os << indent << "SmoothingWindow: " << this->SmoothingWindow << " s\n";
}

int vtkMocapKeyFrames::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMocapKeyFrames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("vtkMocapKeyFrames needs a motion index (vtkImageData) on its input");
    return 0;
  }
  mocap::index::IndexView index;
  std::string error;
  if (!index.Bind(input, error, mocap::index::IndexView::AnglesOnly))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const double rate = index.FrameRate();
  if (!(rate > 0.0))
  {
    vtkErrorMacro("the index has no positive frame rate (field FrameRate or x spacing)");
    return 0;
  }
  const int halfWidth = mocap::index::SavitzkyGolayHalfWidth(this->SmoothingWindow, rate);
  const auto spacingFrames = static_cast<long long>(std::ceil(this->MinimumSpacing * rate));
  const auto keys = mocap::index::KeyFrames(index.Angles(), index.Frames(), index.Rows(), rate,
    halfWidth, spacingFrames, this->Threshold, this->MaximumNumberOfKeyFrames, nullptr);

  vtkNew<vtkIdTypeArray> frame;
  frame->SetName("Frame");
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  vtkNew<vtkDoubleArray> score;
  score->SetName("Score");
  for (const auto& k : keys)
  {
    frame->InsertNextValue(static_cast<vtkIdType>(k.Frame));
    time->InsertNextValue(index.FrameTime(k.Frame));
    score->InsertNextValue(k.Score);
  }
  output->Initialize();
  output->AddColumn(frame);
  output->AddColumn(time);
  output->AddColumn(score);
  this->UpdateProgress(1.0);
  return 1;
}
