mocap_add_gtest(TestMocapAngleChart
  SOURCES TestMocapAngleChart.cxx
  LINK MocapVTK::RenderingCharts MocapVTK::FiltersMotionIndex MocapVTK::CommonCore
    VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingCore
    VTK::IOImage VTK::ImagingCore
  LABELS unit)
target_compile_definitions(TestMocapAngleChart PRIVATE
  "MOCAP_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\"")
if (TARGET MocapVTK::IOBVH)
  target_link_libraries(TestMocapAngleChart PRIVATE MocapVTK::IOBVH)
  target_compile_definitions(TestMocapAngleChart PRIVATE MOCAP_HAVE_BVH=1)
endif ()
vtk_module_autoinit(TARGETS TestMocapAngleChart
  MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
    VTK::InteractionStyle VTK::RenderingGL2PSOpenGL2)
target_link_libraries(TestMocapAngleChart PRIVATE VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingGL2PSOpenGL2)
