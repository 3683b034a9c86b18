set(classes
  vtkMocapIndexDerivative
  vtkMocapIndexStrip
  vtkMocapKeyFrames
  vtkMocapMotionIndex)

set(nowrap_classes
  MocapIndexView
  MocapMotionIndexKernels)

set(headers
  MocapIndexArrays.h)

vtk_module_add_module(MocapVTK::FiltersMotionIndex
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  HEADERS ${headers})
