set(classes
  vtkMocapGapFill)

set(nowrap_classes
  MocapGapFill)

vtk_module_add_module(MocapVTK::FiltersInterpolation
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(MocapVTK::FiltersInterpolation PUBLIC Eigen3::Eigen)
