/**
 * @class   vtkMocapIndexChart
 * @brief   The index-strip view: a motion index (or its velocity or acceleration) as a colour
 *          strip with row labels, a time axis in seconds, the take's events, a colour bar
 *          with the scale in its units, a cursor at the current time and a selection.
 *
 * Input: SetIndex(image) with an image of vtkMocapMotionIndex or vtkMocapIndexDerivative
 * (F x R x 1, x in seconds; point data `Colour` and the array field data `ValueArray` names;
 * field data `RowNames`). The strip is binned to at most TargetWidth columns, each the frame of
 * largest |value| in its bin (as vtkMocapIndexStrip, so a short event is not averaged away);
 * the first row (RightHand) is at the top, as in the paper.
 *
 * Axes: left, the row names; bottom, "time (s)" over the take's span (frame edges). The colour
 * bar (GetColourLegend(), a child item placed by LayOut) shows the colour rule of the value:
 * red +scale, yellow 0, green -scale, where scale is field data `ColourScale` when present
 * (physical derivatives), else 90 for angles (°) and 510 for the paper's D; its title is that
 * range ("±90°", "±360 °/s"), since a short bar may tick only 0. The marks
 * (GetMarks(): events, cursor, selection) are drawn over the strip.
 *
 * Settings: TargetWidth (columns, default 1600).
 */
#ifndef vtkMocapIndexChart_h
#define vtkMocapIndexChart_h

#include "MocapVTKRenderingIndexModule.h" // for export macro
#include "vtkChartXY.h"

#include <string> // for std::string

class vtkColorLegend;
class vtkColorTransferFunction;
class vtkImageData;
class vtkMocapStripPlot;
class vtkMocapTimeMarks;

class MOCAPVTKRENDERINGINDEX_EXPORT vtkMocapIndexChart : public vtkChartXY
{
public:
  static vtkMocapIndexChart* New();
  vtkTypeMacro(vtkMocapIndexChart, vtkChartXY);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetClampMacro(TargetWidth, int, 1, 1 << 16);
  vtkGetMacro(TargetWidth, int);
  ///@}

  /// Updates the colour bar too.
  void Update() override;

  /// The index to show. Returns false (and shows nothing) when it is not an index.
  bool SetIndex(vtkImageData* index);

  /**
   * Place the chart so that its plot area (the strip) is `x, y, width, height` in scene
   * pixels, with the colour bar to its right; the row labels and time axis lie outside.
   */
  void LayOut(float x, float y, float width, float height);

  vtkMocapTimeMarks* GetMarks();
  vtkColorLegend* GetColourLegend();
  vtkMocapStripPlot* GetStrip();

  /// The colour scale in use (the value shown full red) and its units' title.
  double GetColourScale() const { return this->ColourScale; }
  std::string GetValueTitle() const { return this->ValueTitle; }

  /// The time span shown (the first frame's start to the last frame's end).
  double GetStartTime() const { return this->Span[0]; }
  double GetEndTime() const { return this->Span[1]; }

protected:
  vtkMocapIndexChart();
  ~vtkMocapIndexChart() override;

  int TargetWidth = 1600;
  double ColourScale = 90.0;
  std::string ValueTitle;
  double Span[2] = { 0.0, 1.0 };

private:
  vtkMocapIndexChart(const vtkMocapIndexChart&) = delete;
  void operator=(const vtkMocapIndexChart&) = delete;

  vtkMocapStripPlot* Strip = nullptr;
  vtkMocapTimeMarks* Marks = nullptr;
  vtkColorLegend* Legend = nullptr;
  vtkColorTransferFunction* Colours = nullptr;
};

#endif
