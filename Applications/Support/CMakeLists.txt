add_library(MocapApplicationSupport STATIC
  MocapApplication.cxx
  MocapOutputs.cxx
  MocapTakeIO.cxx)
target_include_directories(MocapApplicationSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MocapApplicationSupport
  PUBLIC
    CLI11::CLI11
    nlohmann_json::nlohmann_json
    MocapVTK::CommonCore
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOCore
  PRIVATE
    VTK::CommonMisc # vtkErrorCode
    MocapVTK::IOBVH
    MocapVTK::IOCSV
    VTK::IOImage)
foreach (optional_module IN ITEMS IOHDF5 IOC3D IOTRC IOSensorTable)
  if (TARGET MocapVTK::${optional_module})
    target_link_libraries(MocapApplicationSupport PRIVATE MocapVTK::${optional_module})
  endif ()
endforeach ()

# The X display check (and private Xvfb) of the programs that render.
find_package(X11 REQUIRED)
add_library(MocapDisplaySupport STATIC MocapDisplay.cxx)
target_include_directories(MocapDisplaySupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MocapDisplaySupport PRIVATE X11::X11)
