add_executable(mocap-fill mocap-fill.cxx)
target_link_libraries(mocap-fill PRIVATE MocapApplicationSupport MocapVTK::FiltersInterpolation
  MocapVTK::FiltersKinematics)
install(TARGETS mocap-fill RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
