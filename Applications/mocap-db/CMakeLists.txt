add_executable(mocap-db mocap-db.cxx)
target_link_libraries(mocap-db PRIVATE MocapApplicationSupport MocapVTK::IODatabase
  MocapVTK::ParallelBatch MocapVTK::IOHDF5 MocapVTK::FiltersMotionIndex
  MocapVTK::FiltersInterpolation VTK::IOImage
  VTK::ParallelCore)
install(TARGETS mocap-db RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
