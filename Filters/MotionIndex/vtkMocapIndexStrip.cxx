#include "vtkMocapIndexStrip.h"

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
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapIndexStrip);

namespace
{
long long Columns(long long frames, int target)
{
  return (target > 0 && frames > target) ? target : frames;
}
} // namespace

void vtkMocapIndexStrip::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RowHeight: " << this->RowHeight << "\n";
  os << indent << "TargetWidth: " << this->TargetWidth << (this->TargetWidth ? "" : " (none)")
     << "\n";
  os << indent << "EventTicks: " << (this->EventTicks ? "on" : "off") << "\n";
}

int vtkMocapIndexStrip::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int in[6] = { 0, -1, 0, -1, 0, 0 };
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), in);
  }
  const long long frames = in[1] - in[0] + 1;
  const int rows = in[3] - in[2] + 1;
  const long long w = Columns(frames, this->TargetWidth);
  const int out[6] = { 0, static_cast<int>(w) - 1, 0, rows * this->RowHeight - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), out, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkMocapIndexStrip::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Binning needs every frame of every row, whatever part of the picture is asked for.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  }
  return 1;
}

int vtkMocapIndexStrip::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("vtkMocapIndexStrip needs a motion index (vtkImageData) on its input");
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
  const long long w = Columns(frames, this->TargetWidth);
  const int h = this->RowHeight;

  std::vector<std::uint8_t> binned;
  const std::uint8_t* rgb = index.Colours();
  if (w != frames)
  {
    binned.resize(static_cast<std::size_t>(w) * rows * 3);
    std::vector<double> binnedValues(static_cast<std::size_t>(w) * rows);
    mocap::index::BinLargestMagnitude(
      index.Values(), rgb, frames, rows, w, binnedValues.data(), binned.data());
    rgb = binned.data();
  }
  this->UpdateProgress(0.5);

  output->SetExtent(0, static_cast<int>(w) - 1, 0, rows * h - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName(mocap::index::arrays::Colour);
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(w * rows * h);
  std::uint8_t* out = pixels->GetPointer(0);
  for (int r = 0; r < rows; ++r)
  {
    // Row r of the index fills pixel rows [ (rows-1-r) h, (rows-r) h ): the first at the top.
    const std::uint8_t* src = rgb + 3 * static_cast<long long>(r) * w;
    for (int k = 0; k < h; ++k)
    {
      const long long y = static_cast<long long>(rows - 1 - r) * h + k;
      std::memcpy(out + 3 * y * w, src, static_cast<std::size_t>(3 * w));
    }
  }
  if (this->EventTicks)
  {
    // A thin black tick at each event's column, over the top quarter of each row band: on the
    // rows of the event's side when its context is Left or Right, else on every row.
    const auto& names = index.RowNames();
    const int tick = std::max(1, h / 4);
    for (const auto& e : index.Events())
    {
      const long long c = std::min(w - 1, e.Frame * w / std::max(1LL, frames));
      for (int r = 0; r < rows; ++r)
      {
        const std::string& name = names[r];
        if ((e.Context == "Left" || e.Context == "Right") && name.rfind(e.Context, 0) != 0)
        {
          continue;
        }
        for (int k = 0; k < tick; ++k)
        {
          const long long y = static_cast<long long>(rows - r) * h - 1 - k; // top of the band
          std::uint8_t* p = out + 3 * (y * w + c);
          p[0] = p[1] = p[2] = 0;
        }
      }
    }
  }
  output->GetPointData()->SetScalars(pixels);
  vtkFieldData* fd = output->GetFieldData();
  if (auto* names = input->GetFieldData()->GetAbstractArray(mocap::index::arrays::RowNames))
  {
    fd->AddArray(names);
  }
  vtkMocapTake::SetFieldDouble(fd, mocap::index::arrays::FramesPerColumn,
    static_cast<double>(frames) / static_cast<double>(w));
  this->UpdateProgress(1.0);
  return 1;
}
