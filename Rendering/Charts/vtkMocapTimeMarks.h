/**
 * @class   vtkMocapTimeMarks
 * @brief   A plot of marks against time for a vtkChartXY: vertical event lines with labels,
 *          a cursor line and a shaded selection.
 *
 * Drawn in the chart's data coordinates, x in seconds, over the y range [YMin, YMax]. Events
 * are thin lines coloured by context (Left orange, Right blue, otherwise dark grey, the
 * skeleton view's side colours) with their label at the top (a label that would overprint the
 * one before it goes a line lower); the cursor is a thick dark red
 * line; the selection a translucent blue band. The plot has no bounds of its own, so it never
 * changes the chart's axis ranges.
 *
 * Settings: the y span (default 0 to 1), events (AddEvent / RemoveAllEvents, or
 * SetEventsFromTake reading field data `EventTimes`, `EventLabels`, `EventContexts`),
 * CursorTime (NaN = none), SelectionRange (t0, t1; t1 <= t0 = none), ShowEventLabels (default true).
 */
#ifndef vtkMocapTimeMarks_h
#define vtkMocapTimeMarks_h

#include "MocapVTKRenderingChartsModule.h" // for export macro
#include "vtkPlot.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkFieldData;

class MOCAPVTKRENDERINGCHARTS_EXPORT vtkMocapTimeMarks : public vtkPlot
{
public:
  static vtkMocapTimeMarks* New();
  vtkTypeMacro(vtkMocapTimeMarks, vtkPlot);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool Paint(vtkContext2D* painter) override;
  void GetBounds(double bounds[4]) override;

  ///@{
  vtkSetMacro(YMin, double);
  vtkGetMacro(YMin, double);
  vtkSetMacro(YMax, double);
  vtkGetMacro(YMax, double);
  vtkSetMacro(CursorTime, double);
  vtkGetMacro(CursorTime, double);
  vtkSetVector2Macro(SelectionRange, double);
  vtkGetVector2Macro(SelectionRange, double);
  vtkSetMacro(ShowEventLabels, bool);
  vtkGetMacro(ShowEventLabels, bool);
  ///@}

  /// An event at `time` seconds; `context` "Left", "Right" or anything else.
  void AddEvent(double time, const std::string& label, const std::string& context);
  void RemoveAllEvents();
  int GetNumberOfEvents() const { return static_cast<int>(this->Events.size()); }
  /// Read the take's events from its field data (nothing when it has none).
  void SetEventsFromTake(vtkFieldData* takeFieldData);

protected:
  vtkMocapTimeMarks();
  ~vtkMocapTimeMarks() override = default;

  double YMin = 0.0;
  double YMax = 1.0;
  double CursorTime;
  double SelectionRange[2] = { 0.0, 0.0 };
  bool ShowEventLabels = true;

  struct Event
  {
    double Time;
    std::string Label;
    std::string Context;
  };
  std::vector<Event> Events;

private:
  vtkMocapTimeMarks(const vtkMocapTimeMarks&) = delete;
  void operator=(const vtkMocapTimeMarks&) = delete;
};

#endif
