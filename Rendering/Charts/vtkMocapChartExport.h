/**
 * @class   vtkMocapChartExport
 * @brief   Writes what a render window shows as PNG (raster), SVG (vtkGL2PSExporter) or PDF
 *          (vtkPDFExporter), by the file's extension, replacing the file atomically.
 *
 * PNG works for anything the window shows. SVG and PDF are vector formats meant for charts
 * (vtkContextActor scenes: vtkChartXY, vtkMocapAngleChart, vtkMocapIndexChart): text, lines
 * and axes stay sharp; VTK's PDF exporter draws only the 2-D context items.
 */
#ifndef vtkMocapChartExport_h
#define vtkMocapChartExport_h

#include "MocapVTKRenderingChartsModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class vtkRenderWindow;

class MOCAPVTKRENDERINGCHARTS_EXPORT vtkMocapChartExport : public vtkObject
{
public:
  static vtkMocapChartExport* New();
  vtkTypeMacro(vtkMocapChartExport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Render `window` and write it to `path` (.png, .svg or .pdf). Returns "" on success,
   * otherwise one sentence naming the file and the problem (the old file is then untouched).
   */
  static std::string Write(vtkRenderWindow* window, const std::string& path);

  /// Whether Write knows the extension of `path` (png, svg, pdf; any letter case).
  static bool IsWritable(const std::string& path);

protected:
  vtkMocapChartExport() = default;
  ~vtkMocapChartExport() override = default;

private:
  vtkMocapChartExport(const vtkMocapChartExport&) = delete;
  void operator=(const vtkMocapChartExport&) = delete;
};

#endif
