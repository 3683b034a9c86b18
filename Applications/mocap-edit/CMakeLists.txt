add_executable(mocap-edit mocap-edit.cxx)
target_link_libraries(mocap-edit PRIVATE MocapApplicationSupport MocapVTK::FiltersEditing)
install(TARGETS mocap-edit RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
