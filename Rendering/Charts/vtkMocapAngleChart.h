/**
 * @class   vtkMocapAngleChart
 * @brief   A vtkChartXY of series against time: the motion index's feature angles (or their
 *          derivatives), joint angles, or any take-derived table, with the take's events.
 *
 * Input, one of:
 * - SetIndex(image): a motion index or a derivative of one (vtkMocapMotionIndex,
 *   vtkMocapIndexDerivative): one line per row (field data `RowNames`) of the array its field
 *   data `ValueArray` names, x = the image's time axis (origin + i * spacing, seconds);
 * - SetSeries(table): column 0 is time in seconds, every other numeric column a line.
 * NaN values (missing data) leave gaps; a series with no value at all is grey and labelled
 * "NAME (no data)". Lines are coloured by body part and dashed for the
 * left side (a name starting "Left" or "L" + capital), so a grey-scale print still reads.
 *
 * The y axis title comes from the value name: `Angle` "angle (°)", `AngularVelocity`
 * "angular velocity (°/s)", `AngularAcceleration` "angular acceleration (°/s²)", `D` "D
 * (colour difference, paper)"; SetYTitle overrides it. The x axis is "time (s)". Events:
 * GetMarks() (a vtkMocapTimeMarks spanning the y range: events, cursor, selection).
 */
#ifndef vtkMocapAngleChart_h
#define vtkMocapAngleChart_h

#include "MocapVTKRenderingChartsModule.h" // for export macro
#include "vtkChartXY.h"

#include <string> // for std::string

class vtkImageData;
class vtkMocapTimeMarks;
class vtkTable;

class MOCAPVTKRENDERINGCHARTS_EXPORT vtkMocapAngleChart : public vtkChartXY
{
public:
  static vtkMocapAngleChart* New();
  vtkTypeMacro(vtkMocapAngleChart, vtkChartXY);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A motion index (or derivative) as the series. Returns false when it has no values.
  bool SetIndex(vtkImageData* index);
  /// A table as the series (column 0 time in seconds). Returns false when it has no rows.
  bool SetSeries(vtkTable* table, const std::string& valueName);

  /// The y axis title (after SetIndex / SetSeries, which set one from the value name).
  void SetYTitle(const std::string& title);

  /// The marks drawn over the lines (events, cursor, selection).
  vtkMocapTimeMarks* GetMarks();

  /// The axis title for a value array name (see the class description).
  static std::string TitleForValue(const std::string& valueName);

  /// The table plotted (column 0 time), for tests and export.
  vtkTable* GetSeriesTable();

protected:
  vtkMocapAngleChart();
  ~vtkMocapAngleChart() override;

private:
  vtkMocapAngleChart(const vtkMocapAngleChart&) = delete;
  void operator=(const vtkMocapAngleChart&) = delete;

  void Rebuild(const std::string& valueName);
  vtkTable* Series = nullptr;
  vtkMocapTimeMarks* Marks = nullptr;
};

#endif
