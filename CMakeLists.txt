cmake_minimum_required(VERSION 3.16)
# C is needed: Debian's VTK is built with MPI and its HDF5 parts require the C language.
project(MocapVTK VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Modules must be shared libraries, or Python wrapping of them fails.
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Installed programs and Python modules find the libraries without ldconfig.
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/CMake")

# The ParaView plugin is a separate build of these sources against ParaView's own VTK, in the
# chroot of ParaView/chroot/make-chroot.sh (Documentation/ParaView.md); it builds nothing else.
option(MOCAP_PARAVIEW_PLUGIN "Build only the ParaView plugin (needs ParaView 5.11)" OFF)
if (MOCAP_PARAVIEW_PLUGIN)
  add_subdirectory(ParaView)
  return ()
endif ()

option(MOCAP_WRAP_PYTHON "Wrap the modules for Python as the package mocapvtk" ON)
option(MOCAP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MOCAP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(BUILD_TESTING "Build the tests" ON)
set(MOCAP_DATA_DIR "" CACHE PATH
  "Folder of the shared corpus of real capture files (tests that need it are skipped when empty)")

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore IOCore IOImage ImagingCore
  ParallelCore ParallelMPI)
# Rendering (Rendering/*, mocap-figure, mocap-editor): Debian's VTK has all of these.
find_package(VTK 9.1 REQUIRED COMPONENTS
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation FiltersSources
  FiltersHybrid ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  IOExportPDF IOExportGL2PS RenderingGL2PSOpenGL2 InteractionStyle InteractionWidgets IOMovie
  IOOggTheora ImagingCore)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
if (MOCAP_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
endif ()

include(MocapTesting)
if (BUILD_TESTING)
  enable_testing()
  include(CTest)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(Testing/Support)
endif ()

vtk_module_find_modules(mocap_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Common"
  "${CMAKE_CURRENT_SOURCE_DIR}/IO"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Parallel"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")

# Module Testing/ folders hold both the GoogleTest programs (Cxx/) and the fuzzers (Fuzz/).
if (BUILD_TESTING OR MOCAP_BUILD_FUZZERS)
  set(mocap_enable_tests ON)
else ()
  set(mocap_enable_tests OFF)
endif ()
vtk_module_scan(
  MODULE_FILES      ${mocap_module_files}
  WANT_BY_DEFAULT   ON
  PROVIDES_MODULES  mocap_modules
  ENABLE_TESTS      "${mocap_enable_tests}")

vtk_module_build(
  MODULES             ${mocap_modules}
  INSTALL_EXPORT      MocapVTK
  PACKAGE             MocapVTK
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/mocapvtk"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DIRECTORY_NAME "Testing")

if (MOCAP_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

add_subdirectory(Applications)

if (MOCAP_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Benchmarks)
endif ()
if (BUILD_TESTING OR MOCAP_BUILD_FUZZERS)
  add_subdirectory(Testing/Hostile)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing/Python)
  add_subdirectory(Testing/Applications)
  add_subdirectory(Testing/Downstream)
  add_subdirectory(ParaView/Testing)
endif ()

include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/MocapVTKConfig.cmake.in
  "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK/MocapVTKConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK")
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK/MocapVTKConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK/MocapVTKConfig.cmake"
  "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK/MocapVTKConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK")
