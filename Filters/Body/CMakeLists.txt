set(classes
  vtkMocapBodyJoints
  vtkMocapBodyMap)

set(nowrap_classes
  MocapBody
  MocapBodyFunctional)

set(sources
  MocapBodyClusters.cxx
  MocapBodyEvaluate.cxx
  MocapBodyJSON.cxx
  MocapBodyMarkerSets.cxx
  MocapBodyNames.cxx
  MocapBodySkeletonMaps.cxx)

set(private_headers
  MocapBodyMaps.h
  MocapBodyNames.h)

vtk_module_add_module(MocapVTK::FiltersBody
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
find_package(nlohmann_json 3 REQUIRED)
vtk_module_link(MocapVTK::FiltersBody PRIVATE nlohmann_json::nlohmann_json)
vtk_module_link(MocapVTK::FiltersBody PUBLIC Eigen3::Eigen)
