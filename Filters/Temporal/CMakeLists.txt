set(classes
  vtkMocapSkeleton
  vtkMocapTrajectories)

set(nowrap_classes
  MocapSkeletonKernels)

vtk_module_add_module(MocapVTK::FiltersTemporal
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
