add_executable(mocap-info mocap-info.cxx)
target_link_libraries(mocap-info PRIVATE MocapApplicationSupport MocapVTK::FiltersBody)
install(TARGETS mocap-info RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
