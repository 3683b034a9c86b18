set(classes
  vtkMocapAngleChart
  vtkMocapChartExport
  vtkMocapTimeMarks)

vtk_module_add_module(MocapVTK::RenderingCharts
  CLASSES ${classes})
