#include "vtkMocapIndexChart.h"

#include "MocapMotionIndexKernels.h"
#include "vtkMocapAngleChart.h"
#include "vtkMocapStripPlot.h"
#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkAxis.h"
#include "vtkColorLegend.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <vector>

vtkStandardNewMacro(vtkMocapIndexChart);

vtkMocapIndexChart::vtkMocapIndexChart()
{
  this->Strip = vtkMocapStripPlot::New();
  this->Marks = vtkMocapTimeMarks::New();
  this->Marks->SetShowEventLabels(false);
  this->Legend = vtkColorLegend::New();
  this->Colours = vtkColorTransferFunction::New();
  this->Legend->SetTransferFunction(this->Colours);
  this->Legend->SetOrientation(vtkColorLegend::VERTICAL);
  this->Legend->DrawBorderOff();
  this->Legend->GetLabelProperties()->SetFontSize(11);
  this->AddItem(this->Legend);
  this->GetAxis(vtkAxis::BOTTOM)->SetTitle("time (s)");
  this->GetAxis(vtkAxis::LEFT)->SetTitle("");
  this->GetAxis(vtkAxis::LEFT)->SetGridVisible(false);
  this->GetAxis(vtkAxis::BOTTOM)->SetGridVisible(false);
  this->SetShowLegend(false);
}

vtkMocapIndexChart::~vtkMocapIndexChart()
{
  this->Strip->Delete();
  this->Marks->Delete();
  this->Legend->Delete();
  this->Colours->Delete();
}

vtkMocapTimeMarks* vtkMocapIndexChart::GetMarks()
{
  return this->Marks;
}

vtkColorLegend* vtkMocapIndexChart::GetColourLegend()
{
  return this->Legend;
}

vtkMocapStripPlot* vtkMocapIndexChart::GetStrip()
{
  return this->Strip;
}

bool vtkMocapIndexChart::SetIndex(vtkImageData* index)
{
  if (!index)
  {
    this->Strip->SetImage(nullptr);
    return false;
  }
  vtkFieldData* fd = index->GetFieldData();
  std::string valueName = vtkMocapTake::GetFieldString(fd, "ValueArray");
  if (valueName.empty())
  {
    valueName = "Angle";
  }
  auto* values = vtkDataArray::SafeDownCast(index->GetPointData()->GetArray(valueName.c_str()));
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(index->GetPointData()->GetArray("Colour"));
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("RowNames"));
  int dims[3];
  index->GetDimensions(dims);
  const long long frames = dims[0];
  const int rows = dims[1];
  if (!values || !rgb || frames < 1 || rows < 1 || rgb->GetNumberOfComponents() != 3 ||
    values->GetNumberOfTuples() != frames * rows)
  {
    vtkErrorMacro("input is not a motion index (no " << valueName << " and Colour arrays)");
    this->Strip->SetImage(nullptr);
    return false;
  }
  std::vector<double> v(static_cast<std::size_t>(frames * rows));
  for (long long i = 0; i < frames * rows; ++i)
  {
    v[i] = values->GetTuple1(i);
  }
  const long long width = std::min<long long>(frames, this->TargetWidth);
  std::vector<double> binned(static_cast<std::size_t>(width * rows));
  std::vector<std::uint8_t> binnedRgb(static_cast<std::size_t>(3 * width * rows));
  mocap::index::BinLargestMagnitude(
    v.data(), rgb->GetPointer(0), frames, rows, width, binned.data(), binnedRgb.data());

  vtkNew<vtkImageData> picture;
  picture->SetDimensions(static_cast<int>(width), rows, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(picture->GetScalarPointer());
  for (int r = 0; r < rows; ++r)
  {
    // Row 0 at the top of the picture.
    const unsigned char* src = binnedRgb.data() + 3 * width * r;
    std::copy(src, src + 3 * width, out + 3 * width * (rows - 1 - r));
  }
  double origin[3], spacing[3];
  index->GetOrigin(origin);
  index->GetSpacing(spacing);
  this->Span[0] = origin[0];
  this->Span[1] = origin[0] + frames * spacing[0];
  this->Strip->SetImage(picture);
  this->Strip->SetRectangle(this->Span[0], this->Span[1], 0.0, rows);
  // The two plots are added once; a new index only changes them (re-adding plots to a
  // vtkChartXY after ClearPlots left the chart blank).
  if (this->GetNumberOfPlots() == 0)
  {
    this->AddPlot(this->Strip);
    this->AddPlot(this->Marks);
  }
  this->Marks->SetYMin(0.0);
  this->Marks->SetYMax(rows);

  vtkAxis* left = this->GetAxis(vtkAxis::LEFT);
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  for (int r = 0; r < rows; ++r)
  {
    ticks->InsertNextValue(rows - 1 - r + 0.5);
    labels->InsertNextValue(names && r < names->GetNumberOfValues() ? names->GetValue(r)
                                                                    : "row " + std::to_string(r));
  }
  left->SetCustomTickPositions(ticks, labels);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(0.0, rows);
  vtkAxis* bottom = this->GetAxis(vtkAxis::BOTTOM);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(this->Span[0], this->Span[1]);

  const double given = vtkMocapTake::GetFieldDouble(fd, "ColourScale", 0.0);
  this->ColourScale = given > 0 ? given : (valueName == "D" ? 510.0 : 90.0);
  this->ValueTitle = vtkMocapAngleChart::TitleForValue(valueName);
  // The index's colour rule: linear from green (-scale) to yellow (0) to red (+scale).
  this->Colours->RemoveAllPoints();
  this->Colours->SetColorSpaceToRGB();
  this->Colours->AddRGBPoint(-this->ColourScale, 0.0, 1.0, 0.0);
  this->Colours->AddRGBPoint(0.0, 1.0, 1.0, 0.0);
  this->Colours->AddRGBPoint(this->ColourScale, 1.0, 0.0, 0.0);
  // The bar is short: its title gives the full-colour values (its own ticks may show only 0).
  char range[64];
  std::snprintf(range, sizeof(range), "\xC2\xB1%g", this->ColourScale);
  const std::string unit = valueName == "Angle" ? "\xC2\xB0"
    : valueName == "AngularVelocity"            ? " \xC2\xB0/s"
    : valueName == "AngularAcceleration"        ? " \xC2\xB0/s\xC2\xB2"
    : valueName == "D"                          ? " D"
                                                : "";
  this->Legend->SetTitle(std::string(range) + unit);
  this->Modified();
  return true;
}

void vtkMocapIndexChart::Update()
{
  this->Superclass::Update();
  // The colour bar paints a picture of its colours that only its Update makes (it needs the
  // scene, so not before the chart is in one).
  this->Legend->Update();
}

void vtkMocapIndexChart::LayOut(float x, float y, float width, float height)
{
  this->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
  this->SetSize(vtkRectf(x, y, width, height));
  this->Legend->SetPosition(vtkRectf(x + width + 18.0f, y, 14.0f, std::max(20.0f, height)));
}

void vtkMocapIndexChart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetWidth: " << this->TargetWidth << "\n";
  os << indent << "ColourScale: " << this->ColourScale << "\n";
}
