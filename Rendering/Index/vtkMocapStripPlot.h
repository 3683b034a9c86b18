/**
 * @class   vtkMocapStripPlot
 * @brief   A vtkChartXY plot that draws an RGB picture over a rectangle of the chart's data
 *          coordinates: the colour strip of a motion index over [t0, t1] x [0, rows].
 *
 * SetImage: an unsigned-char image of 3 or 4 components, W x H x 1 (e.g. the binned strip
 * vtkMocapIndexChart makes); SetRectangle: where it goes in data coordinates. Its bounds are
 * the rectangle, so the chart's automatic axes fit it.
 */
#ifndef vtkMocapStripPlot_h
#define vtkMocapStripPlot_h

#include "MocapVTKRenderingIndexModule.h" // for export macro
#include "vtkPlot.h"

class vtkImageData;

class MOCAPVTKRENDERINGINDEX_EXPORT vtkMocapStripPlot : public vtkPlot
{
public:
  static vtkMocapStripPlot* New();
  vtkTypeMacro(vtkMocapStripPlot, vtkPlot);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool Paint(vtkContext2D* painter) override;
  void GetBounds(double bounds[4]) override;

  void SetImage(vtkImageData* image);
  vtkImageData* GetImage() { return this->Image; }

  /// x0, x1, y0, y1 in data coordinates.
  vtkSetVector4Macro(Rectangle, double);
  vtkGetVector4Macro(Rectangle, double);

protected:
  vtkMocapStripPlot() = default;
  ~vtkMocapStripPlot() override;

  vtkImageData* Image = nullptr;
  double Rectangle[4] = { 0, 1, 0, 1 };

private:
  vtkMocapStripPlot(const vtkMocapStripPlot&) = delete;
  void operator=(const vtkMocapStripPlot&) = delete;
};

#endif
