add_executable(mocap-angles mocap-angles.cxx)
target_link_libraries(mocap-angles PRIVATE MocapApplicationSupport MocapVTK::FiltersKinematics)
install(TARGETS mocap-angles RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
