set(classes
  vtkMocapBatch)

# The plan: which rank does which take (by size), and safe output names.
set(nowrap_classes
  MocapBatchPlan)

vtk_module_add_module(MocapVTK::ParallelBatch
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
vtk_module_link(MocapVTK::ParallelBatch PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
