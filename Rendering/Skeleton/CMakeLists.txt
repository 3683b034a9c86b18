set(classes
  vtkMocapKeyPoseView
  vtkMocapSkeletonView)

set(nowrap_classes
  MocapSkeletonScene)

vtk_module_add_module(MocapVTK::RenderingSkeleton
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(MocapVTK::RenderingSkeleton PUBLIC Eigen3::Eigen)
