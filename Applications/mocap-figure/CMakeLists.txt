add_executable(mocap-figure mocap-figure.cxx MocapFigure.cxx)
target_link_libraries(mocap-figure PRIVATE
  MocapApplicationSupport MocapDisplaySupport
  MocapVTK::RenderingSkeleton MocapVTK::RenderingIndex MocapVTK::RenderingCharts
  MocapVTK::FiltersTemporal MocapVTK::FiltersMotionIndex MocapVTK::FiltersBody
  VTK::RenderingCore VTK::RenderingContext2D VTK::RenderingFreeType VTK::IOMovie
  VTK::IOOggTheora VTK::ChartsCore)
vtk_module_autoinit(TARGETS mocap-figure
  MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
    VTK::RenderingGL2PSOpenGL2 VTK::InteractionStyle)
target_link_libraries(mocap-figure PRIVATE VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingGL2PSOpenGL2 VTK::InteractionStyle)
install(TARGETS mocap-figure RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
