#include "vtkMocapAngleChart.h"

#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkAxis.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkMocapAngleChart);

namespace
{
bool IsLeftName(const std::string& name)
{
  return name.rfind("Left", 0) == 0 || name.rfind("left", 0) == 0 ||
    (name.size() > 1 && name[0] == 'L' && std::isupper(static_cast<unsigned char>(name[1])));
}

// Colour by body part (hands, elbows, waist, knees, feet), then a palette for other names.
void ColourFor(const std::string& name, int i, unsigned char rgb[3])
{
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const unsigned char parts[][3] = { { 31, 119, 180 }, { 44, 160, 44 }, { 20, 20, 20 },
    { 214, 39, 40 }, { 148, 103, 189 } };
  const char* keys[] = { "hand", "elbow", "waist", "knee", "foot" };
  for (int k = 0; k < 5; ++k)
  {
    if (lower.find(keys[k]) != std::string::npos)
    {
      std::copy(parts[k], parts[k] + 3, rgb);
      return;
    }
  }
  static const unsigned char palette[][3] = { { 31, 119, 180 }, { 255, 127, 14 },
    { 44, 160, 44 }, { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 },
    { 127, 127, 127 }, { 188, 189, 34 }, { 23, 190, 207 } };
  std::copy(palette[i % 10], palette[i % 10] + 3, rgb);
}
} // namespace

vtkMocapAngleChart::vtkMocapAngleChart()
{
  this->Series = vtkTable::New();
  this->Marks = vtkMocapTimeMarks::New();
  this->GetAxis(vtkAxis::BOTTOM)->SetTitle("time (s)");
  this->SetShowLegend(true);
}

vtkMocapAngleChart::~vtkMocapAngleChart()
{
  this->Series->Delete();
  this->Marks->Delete();
}

vtkMocapTimeMarks* vtkMocapAngleChart::GetMarks()
{
  return this->Marks;
}

vtkTable* vtkMocapAngleChart::GetSeriesTable()
{
  return this->Series;
}

std::string vtkMocapAngleChart::TitleForValue(const std::string& valueName)
{
  if (valueName == "Angle")
  {
    return "angle (\xC2\xB0)";
  }
  if (valueName == "AngularVelocity")
  {
    return "angular velocity (\xC2\xB0/s)";
  }
  if (valueName == "AngularAcceleration")
  {
    return "angular acceleration (\xC2\xB0/s\xC2\xB2)";
  }
  if (valueName == "D")
  {
    return "D (colour difference, paper)";
  }
  return valueName;
}

void vtkMocapAngleChart::SetYTitle(const std::string& title)
{
  this->GetAxis(vtkAxis::LEFT)->SetTitle(title);
}

bool vtkMocapAngleChart::SetIndex(vtkImageData* index)
{
  if (!index)
  {
    return false;
  }
  const std::string valueName = vtkMocapTake::GetFieldString(index->GetFieldData(), "ValueArray");
  auto* values = vtkDataArray::SafeDownCast(
    index->GetPointData()->GetArray(valueName.empty() ? "Angle" : valueName.c_str()));
  auto* names =
    vtkStringArray::SafeDownCast(index->GetFieldData()->GetAbstractArray("RowNames"));
  int dims[3];
  index->GetDimensions(dims);
  if (!values || dims[0] < 1 || values->GetNumberOfTuples() < vtkIdType(dims[0]) * dims[1])
  {
    return false;
  }
  double origin[3], spacing[3];
  index->GetOrigin(origin);
  index->GetSpacing(spacing);
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  time->SetNumberOfValues(dims[0]);
  for (int f = 0; f < dims[0]; ++f)
  {
    time->SetValue(f, origin[0] + f * spacing[0]);
  }
  table->AddColumn(time);
  for (int r = 0; r < dims[1]; ++r)
  {
    vtkNew<vtkDoubleArray> column;
    const std::string name =
      names && r < names->GetNumberOfValues() ? names->GetValue(r) : "row " + std::to_string(r);
    column->SetName(name.c_str());
    column->SetNumberOfValues(dims[0]);
    for (int f = 0; f < dims[0]; ++f)
    {
      column->SetValue(f, values->GetTuple1(static_cast<vtkIdType>(r) * dims[0] + f));
    }
    table->AddColumn(column);
  }
  this->Series->ShallowCopy(table);
  this->Rebuild(valueName.empty() ? "Angle" : valueName);
  return true;
}

bool vtkMocapAngleChart::SetSeries(vtkTable* table, const std::string& valueName)
{
  if (!table || table->GetNumberOfRows() == 0 || table->GetNumberOfColumns() < 2)
  {
    return false;
  }
  this->Series->ShallowCopy(table);
  this->Rebuild(valueName);
  return true;
}

void vtkMocapAngleChart::Rebuild(const std::string& valueName)
{
  this->ClearPlots();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType c = 1; c < this->Series->GetNumberOfColumns(); ++c)
  {
    auto* column = vtkDataArray::SafeDownCast(this->Series->GetColumn(c));
    if (!column)
    {
      continue;
    }
    bool any = false;
    for (vtkIdType i = 0; i < column->GetNumberOfTuples(); ++i)
    {
      const double v = column->GetTuple1(i);
      if (std::isfinite(v))
      {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        any = true;
      }
    }
    const std::string name = this->Series->GetColumnName(c) ? this->Series->GetColumnName(c) : "";
    vtkPlot* line = this->AddPlot(vtkChart::LINE);
    line->SetInputData(this->Series, 0, c);
    unsigned char rgb[3];
    ColourFor(name, static_cast<int>(c - 1), rgb);
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(1.5f);
    if (IsLeftName(name))
    {
      line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    if (!any)
    {
      // A series with no value at all (a row the body map cannot make): said in the key,
      // in grey, rather than listed in a colour no line has.
      line->SetColor(150, 150, 150, 255);
      line->SetLabel(name + " (no data)");
    }
    else
    {
      line->SetLabel(name);
    }
  }
  if (!(hi >= lo))
  {
    lo = -1.0;
    hi = 1.0;
  }
  const double pad = 0.05 * std::max(hi - lo, 1e-9);
  vtkAxis* left = this->GetAxis(vtkAxis::LEFT);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(lo - pad, hi + pad);
  left->SetTitle(TitleForValue(valueName));
  vtkAxis* bottom = this->GetAxis(vtkAxis::BOTTOM);
  auto* time = vtkDataArray::SafeDownCast(this->Series->GetColumn(0));
  if (time && time->GetNumberOfTuples() > 0)
  {
    const double t0 = time->GetTuple1(0);
    double t1 = time->GetTuple1(time->GetNumberOfTuples() - 1);
    if (!(t1 > t0))
    {
      t1 = t0 + 1.0;
    }
    bottom->SetBehavior(vtkAxis::FIXED);
    bottom->SetRange(t0, t1);
  }
  this->Marks->SetYMin(lo - pad);
  this->Marks->SetYMax(hi + pad);
  this->AddPlot(this->Marks);
  this->Marks->SetLegendVisibility(false);
}

void vtkMocapAngleChart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Series columns: " << this->Series->GetNumberOfColumns() << "\n";
}
