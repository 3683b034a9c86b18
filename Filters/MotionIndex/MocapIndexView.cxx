#include "MocapIndexView.h"

#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace index
{
bool IndexView::Bind(vtkImageData* image, std::string& error, Needs needs, bool allowEmpty)
{
  *this = IndexView();
  const char* what = "input is not a motion index: it needs a 3-component unsigned char "
                     "`Colour`, the double array named by field data `ValueArray`, and F x R x "
                     "1 points";
  const char* anglesWhat =
    "input is not a motion index: it needs a double `Angle` on F x R x 1 points";
  if (!image)
  {
    error = "input is not a motion index: there is no image";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType n = image->GetNumberOfPoints();
  vtkFieldData* fd = image->GetFieldData();
  const std::string valueName = vtkMocapTake::GetFieldString(fd, arrays::ValueArray);
  auto* colour = vtkUnsignedCharArray::SafeDownCast(
    image->GetPointData()->GetAbstractArray(arrays::Colour));
  auto* values = valueName.empty()
    ? nullptr
    : vtkDoubleArray::SafeDownCast(image->GetPointData()->GetAbstractArray(valueName.c_str()));
  auto* angle =
    vtkDoubleArray::SafeDownCast(image->GetPointData()->GetAbstractArray(arrays::Angle));
  const bool anglesOk =
    angle && angle->GetNumberOfTuples() == n && angle->GetNumberOfComponents() == 1;
  const bool coloursOk = colour && colour->GetNumberOfComponents() == 3 &&
    colour->GetNumberOfTuples() == n && values && values->GetNumberOfTuples() == n &&
    values->GetNumberOfComponents() == 1;
  if (dims[2] != 1 || (n < 1 && !allowEmpty))
  {
    error = needs == AnglesOnly ? anglesWhat : what;
    return false;
  }
  if (needs == AnglesOnly ? !anglesOk : !coloursOk)
  {
    error = needs == AnglesOnly ? anglesWhat : what;
    return false;
  }
  if (!coloursOk)
  {
    colour = nullptr;
    values = angle;
  }
  this->NumberOfFrames = n > 0 ? dims[0] : 0;
  this->NumberOfRows = n > 0 ? dims[1] : 0;
  this->ColourData = colour ? colour->GetPointer(0) : nullptr;
  this->ValueData = values->GetPointer(0);
  this->AngleData = anglesOk ? angle->GetPointer(0) : nullptr;
  this->ValueArrayName = colour ? valueName : std::string(arrays::Angle);
  this->Names.assign(static_cast<std::size_t>(this->NumberOfRows), std::string());
  if (auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::RowNames)))
  {
    for (int r = 0; r < this->NumberOfRows && r < names->GetNumberOfValues(); ++r)
    {
      this->Names[r] = names->GetValue(r);
    }
  }
  this->Order = static_cast<int>(vtkMocapTake::GetFieldDouble(fd, arrays::DerivativeOrder, 0.0));
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  const double rate = vtkMocapTake::GetFieldDouble(
    fd, arrays::FrameRate, spacing[0] > 0.0 ? 1.0 / spacing[0] : 0.0);
  this->Rate = (rate > 0.0 && std::isfinite(rate)) ? rate : 0.0;
  this->Start = origin[0];
  this->Fields = fd;
  return true;
}
std::vector<IndexEvent> IndexView::Events() const
{
  std::vector<IndexEvent> events;
  if (!this->Fields || !(this->Rate > 0.0))
  {
    return events;
  }
  auto* times = vtkDataArray::SafeDownCast(this->Fields->GetAbstractArray(arrays::EventTimes));
  auto* labels =
    vtkStringArray::SafeDownCast(this->Fields->GetAbstractArray(arrays::EventLabels));
  auto* contexts =
    vtkStringArray::SafeDownCast(this->Fields->GetAbstractArray(arrays::EventContexts));
  if (!times || !labels)
  {
    return events;
  }
  const vtkIdType n = std::min<vtkIdType>(times->GetNumberOfTuples(), labels->GetNumberOfValues());
  for (vtkIdType i = 0; i < n; ++i)
  {
    IndexEvent e;
    e.Time = times->GetTuple1(i);
    const double f = std::round((e.Time - this->Start) * this->Rate);
    if (!std::isfinite(f) || f < 0.0 || f >= static_cast<double>(this->NumberOfFrames))
    {
      continue;
    }
    e.Frame = static_cast<long long>(f);
    e.Label = labels->GetValue(i);
    e.Context = contexts && i < contexts->GetNumberOfValues() ? contexts->GetValue(i) : "";
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(),
    [](const IndexEvent& a, const IndexEvent& b) { return a.Time < b.Time; });
  return events;
}
} // namespace index
} // namespace mocap
