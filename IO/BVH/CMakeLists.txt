set(classes
  vtkMocapBVHReader
  vtkMocapBVHWriter)

set(nowrap_classes
  MocapBVHEncoder
  MocapBVHParser
  MocapBVHKinematics)

vtk_module_add_module(MocapVTK::IOBVH
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
find_package(Threads REQUIRED)
vtk_module_link(MocapVTK::IOBVH PRIVATE Threads::Threads)
