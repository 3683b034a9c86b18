# mocap-db-full: the whole program (every command).
add_executable(mocap-db-full mocap-db.cxx MocapAddTakes.cxx)
target_link_libraries(mocap-db-full PRIVATE MocapApplicationSupport MocapVTK::IODatabase
  MocapVTK::ParallelBatch MocapVTK::IOHDF5 MocapVTK::FiltersMotionIndex
  MocapVTK::FiltersInterpolation VTK::IOImage
  VTK::ParallelCore)
# mocap-db: the command users run. It answers `list`/`query ... --json` from the query index
# with the VTK-free index code compiled in (no VTK, HDF5 or MPI library loaded: the program's
# start was most of a query's time) and hands everything else to mocap-db-full.
add_executable(mocap-db mocap-db-launch.cxx
  "${PROJECT_SOURCE_DIR}/IO/Database/MocapQuery.cxx"
  "${PROJECT_SOURCE_DIR}/IO/Database/MocapQueryIndex.cxx")
target_include_directories(mocap-db PRIVATE "${PROJECT_SOURCE_DIR}/IO/Database"
  "${PROJECT_BINARY_DIR}/IO/Database")
add_dependencies(mocap-db mocap-db-full)
install(TARGETS mocap-db mocap-db-full RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
