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
# The kernel's numbers are a file format's (derived arrays, Documentation/HDF5Schema.md): no
# fused multiply-add on any target, so every machine computes the same bits.
# -fno-math-errno: sqrt without its errno branch, so that its loop is vectorised too.
set_source_files_properties(MocapBVHKinematics.cxx PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
