#include "vtkMocapIndexDerivative.h"

#include "MocapIndexView.h"

#include "MocapMotionIndexKernels.h"
#include "MocapSampleArrays.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkMocapIndexDerivative);

namespace A = mocap::index::arrays;

void vtkMocapIndexDerivative::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == PaperColour ? "PaperColour" : "Physical") << "\n";
  os << indent << "SmoothingWindow: " << this->SmoothingWindow << " s\n";
  os << indent << "VelocityScale: " << this->VelocityScale << " deg/s\n";
  os << indent << "AccelerationScale: " << this->AccelerationScale << " deg/s^2\n";
}

int vtkMocapIndexDerivative::HalfWidthFor(double frameRate) const
{
  return mocap::index::SavitzkyGolayHalfWidth(this->SmoothingWindow, frameRate);
}

int vtkMocapIndexDerivative::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("vtkMocapIndexDerivative needs a motion index (vtkImageData) on its input");
    return 0;
  }
  output->Initialize();
  mocap::index::IndexView index;
  std::string error;
  if (!index.Bind(input, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const long long frames = index.Frames();
  const int rows = index.Rows();
  const vtkIdType n = input->GetNumberOfPoints();
  const int order = index.DerivativeOrder();
  const double rate = index.FrameRate();
  vtkFieldData* ifd = input->GetFieldData();

  output->CopyStructure(input);
  vtkNew<vtkUnsignedCharArray> outColour;
  outColour->SetName(A::Colour);
  vtkNew<vtkDoubleArray> outValue;
  try
  {
    // Huge-page backed: an hour's index is tens of MB, whose first-touch faults cost more
    // than the arithmetic.
    mocap::AllocateSamples(outColour, 3, n);
    mocap::AllocateSamples(outValue, 1, n);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("cannot allocate the derivative of a " << frames << " x " << rows << " index");
    return 0;
  }
  std::string outName;

  if (this->Mode == PaperColour)
  {
    outName = mocap::index::arrays::D;
    mocap::index::PaperDerivative(index.Colours(), index.Values(), frames, rows,
      outValue->GetPointer(0), outColour->GetPointer(0));
  }
  else
  {
    if (!index.Angles())
    {
      vtkErrorMacro("Physical mode differentiates the `Angle` array, which the input lacks");
      return 0;
    }
    if (order >= 2)
    {
      vtkErrorMacro("the input is already a second derivative (DerivativeOrder "
        << order << "); Physical mode gives velocity and acceleration only");
      return 0;
    }
    if (!(rate > 0.0))
    {
      vtkErrorMacro("the input has no positive frame rate (field FrameRate or x spacing)");
      return 0;
    }
    const int derivative = order + 1;
    outName = derivative == 1 ? mocap::index::arrays::AngularVelocity
                              : mocap::index::arrays::AngularAcceleration;
    mocap::index::SavitzkyGolayDerivative(index.Angles(), frames, rows, rate, derivative,
      this->HalfWidthFor(rate), outValue->GetPointer(0));
    mocap::index::ScaledColours(outValue->GetPointer(0), static_cast<std::size_t>(n),
      derivative == 1 ? this->VelocityScale : this->AccelerationScale, outColour->GetPointer(0));
  }
  this->UpdateProgress(0.9);
  outValue->SetName(outName.c_str());
  output->GetPointData()->AddArray(outValue);
  if (vtkAbstractArray* angle = input->GetPointData()->GetAbstractArray(A::Angle))
  {
    if (index.Angles())
    {
      output->GetPointData()->AddArray(angle);
    }
  }
  output->GetPointData()->SetScalars(outColour);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(ifd);
  vtkMocapTake::SetFieldString(fd, A::ValueArray, outName);
  vtkMocapTake::SetFieldString(
    fd, A::DerivativeMode, this->Mode == PaperColour ? "PaperColour" : "Physical");
  vtkMocapTake::SetFieldDouble(fd, A::DerivativeOrder, order + 1.0);
  if (this->Mode == Physical)
  {
    vtkMocapTake::SetFieldDouble(
      fd, A::ColourScale, order == 0 ? this->VelocityScale : this->AccelerationScale);
    vtkMocapTake::SetFieldDouble(fd, A::SmoothingHalfWidth, this->HalfWidthFor(rate));
  }
  this->UpdateProgress(1.0);
  return 1;
}
