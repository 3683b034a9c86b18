set(classes
  vtkMocapTake
  vtkMocapTakeFilter
  vtkMocapTakeReader)

set(nowrap_classes
  MocapAtomicFile
  MocapFileStamp
  MocapMappedFile
  MocapParallel
  MocapSampleArrays
  MocapTakeView
  MocapTextLines)

set(nowrap_headers
  MocapQuaternion.h
  MocapTakeArrays.h
  MocapTargetClones.h)

vtk_module_add_module(MocapVTK::CommonCore
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  NOWRAP_HEADERS ${nowrap_headers})
vtk_module_link(MocapVTK::CommonCore PUBLIC Eigen3::Eigen)
