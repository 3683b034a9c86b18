add_executable(mocap-editor mocap-editor.cxx)
target_link_libraries(mocap-editor PRIVATE
  MocapApplicationSupport MocapDisplaySupport
  MocapVTK::FiltersEditing MocapVTK::FiltersTemporal MocapVTK::FiltersMotionIndex
  MocapVTK::FiltersBody MocapVTK::RenderingSkeleton MocapVTK::RenderingIndex
  MocapVTK::RenderingCharts MocapVTK::IOHDF5
  VTK::RenderingCore VTK::RenderingContext2D VTK::InteractionStyle VTK::InteractionWidgets
  VTK::ChartsCore VTK::CommonSystem)
vtk_module_autoinit(TARGETS mocap-editor
  MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
    VTK::RenderingGL2PSOpenGL2 VTK::InteractionStyle)
target_link_libraries(mocap-editor PRIVATE VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2
  VTK::RenderingFreeType VTK::RenderingGL2PSOpenGL2 VTK::InteractionStyle)
install(TARGETS mocap-editor RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# The editor holds its own connection to the X display from the start (see OpenDisplay).
find_package(X11 REQUIRED)
target_link_libraries(mocap-editor PRIVATE X11::X11)
