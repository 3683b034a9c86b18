#include "vtkMocapTimeMarks.h"

#include "vtkAbstractArray.h"
#include "vtkBrush.h"
#include "vtkContext2D.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkStringArray.h"
#include "vtkTextProperty.h"
#include "vtkTransform2D.h"
#include "vtkMatrix3x3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapTimeMarks);

vtkMocapTimeMarks::vtkMocapTimeMarks()
  : CursorTime(std::numeric_limits<double>::quiet_NaN())
{
}

void vtkMocapTimeMarks::AddEvent(double time, const std::string& label, const std::string& context)
{
  this->Events.push_back({ time, label, context });
  this->Modified();
}

void vtkMocapTimeMarks::RemoveAllEvents()
{
  this->Events.clear();
  this->Modified();
}

void vtkMocapTimeMarks::SetEventsFromTake(vtkFieldData* fd)
{
  this->RemoveAllEvents();
  auto* times = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray("EventTimes")) : nullptr;
  if (!times)
  {
    return;
  }
  auto* labels = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EventLabels"));
  auto* contexts = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EventContexts"));
  for (vtkIdType i = 0; i < times->GetNumberOfTuples(); ++i)
  {
    const std::string label =
      labels && i < labels->GetNumberOfValues() ? labels->GetValue(i) : std::string();
    const std::string context =
      contexts && i < contexts->GetNumberOfValues() ? contexts->GetValue(i) : std::string();
    this->AddEvent(times->GetTuple1(i), label, context);
  }
}

void vtkMocapTimeMarks::GetBounds(double bounds[4])
{
  // No bounds: the marks follow the chart's axes and never widen them.
  bounds[0] = bounds[2] = 1.0;
  bounds[1] = bounds[3] = -1.0;
}

bool vtkMocapTimeMarks::Paint(vtkContext2D* painter)
{
  const float y0 = static_cast<float>(this->YMin), y1 = static_cast<float>(this->YMax);
  if (this->SelectionRange[1] > this->SelectionRange[0])
  {
    painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    painter->GetBrush()->SetColor(40, 110, 220, 70);
    painter->DrawRect(static_cast<float>(this->SelectionRange[0]), y0,
      static_cast<float>(this->SelectionRange[1] - this->SelectionRange[0]), y1 - y0);
  }
  // The painter's pen is shared: whatever drew before may have left it off.
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  // Labels of events close in time would overprint each other: a label goes on the first
  // line (from the top) where the label before it has ended, in pixels of the plot. The width
  // of a label is estimated from its characters (11-pixel text: about 6.5 pixels each).
  const vtkMatrix3x3* m = painter->GetTransform() ? painter->GetTransform()->GetMatrix() : nullptr;
  const double xScale = m ? std::abs(m->GetElement(0, 0)) : 1.0;
  const double yScale = m ? std::abs(m->GetElement(1, 1)) : 1.0;
  std::vector<const Event*> order;
  for (const Event& e : this->Events)
  {
    order.push_back(&e);
  }
  std::stable_sort(order.begin(), order.end(),
    [](const Event* a, const Event* b) { return a->Time < b->Time; });
  std::vector<double> rowEnds; // the right end of the last label of each line, in pixels
  for (const Event* event : order)
  {
    const Event& e = *event;
    const bool left = e.Context.rfind("Left", 0) == 0 || e.Context.rfind("left", 0) == 0;
    const bool right = e.Context.rfind("Right", 0) == 0 || e.Context.rfind("right", 0) == 0;
    if (left)
    {
      painter->GetPen()->SetColor(230, 97, 0, 255);
    }
    else if (right)
    {
      painter->GetPen()->SetColor(0, 115, 189, 255);
    }
    else
    {
      painter->GetPen()->SetColor(60, 60, 60, 255);
    }
    painter->GetPen()->SetWidth(1.5f);
    const float x = static_cast<float>(e.Time);
    painter->DrawLine(x, y0, x, y1);
    if (this->ShowEventLabels && !e.Label.empty())
    {
      vtkTextProperty* text = painter->GetTextProp();
      text->SetFontSize(11);
      text->SetColor(0.15, 0.15, 0.15);
      text->SetJustificationToLeft();
      text->SetVerticalJustificationToTop();
      text->SetBold(false);
      text->SetItalic(false);
      text->SetOrientation(0.0);
      // The label just right of the line, near the top; a side letter keeps L/R apart
      // when colours are not seen.
      const std::string side = left ? "L " : (right ? "R " : "");
      const std::string shown = side + e.Label;
      const double px = e.Time * xScale;
      std::size_t row = 0;
      while (row < rowEnds.size() && rowEnds[row] + 3.0 > px)
      {
        ++row;
      }
      if (row == rowEnds.size())
      {
        rowEnds.push_back(0.0);
      }
      rowEnds[row] = px + 6.5 * static_cast<double>(shown.size());
      const double down = yScale > 0 ? row * 13.0 / yScale : 0.0;
      painter->DrawString(x, static_cast<float>(y1 - down), shown);
    }
  }
  if (std::isfinite(this->CursorTime))
  {
    painter->GetPen()->SetColor(170, 0, 0, 255);
    painter->GetPen()->SetWidth(2.5f);
    const float x = static_cast<float>(this->CursorTime);
    painter->DrawLine(x, y0, x, y1);
  }
  return true;
}

void vtkMocapTimeMarks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Events: " << this->Events.size() << "\n";
  os << indent << "CursorTime: " << this->CursorTime << "\n";
  os << indent << "Selection: " << this->SelectionRange[0] << " " << this->SelectionRange[1] << "\n";
}
