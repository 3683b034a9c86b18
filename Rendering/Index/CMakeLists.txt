set(classes
  vtkMocapIndexChart
  vtkMocapStripPlot)

vtk_module_add_module(MocapVTK::RenderingIndex
  CLASSES ${classes})
