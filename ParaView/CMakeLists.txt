# The ParaView plugin: a separate build of the same module sources against ParaView 5.11 and
# its VTK 9.2, made in the Debian chroot of ParaView/chroot/make-chroot.sh (Debian's
# python3-paraview conflicts with the libvtk9-dev of the main build). Entered from the
# top-level CMakeLists.txt when MOCAP_PARAVIEW_PLUGIN is ON; Documentation/ParaView.md.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)

# The plugin's modules: every module of the take model, the readers and the filters, found
# from their vtk.module files (a module that lands later is in the plugin without an edit
# here), plus the plugin's own reader adapter; not the take database (IO/Database: no reader
# or filter, and it needs OpenSSL, which the chroot does not have).
set(mocap_paraview_excluded MocapVTK::IODatabase)
vtk_module_find_modules(mocap_paraview_found_files
  "${CMAKE_SOURCE_DIR}/Common"
  "${CMAKE_SOURCE_DIR}/IO"
  "${CMAKE_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Readers")
set(mocap_paraview_module_files)
set(mocap_paraview_modules)
foreach (module_file IN LISTS mocap_paraview_found_files)
  file(STRINGS "${module_file}" module_lines)
  list(FIND module_lines "NAME" name_index)
  math(EXPR name_index "${name_index} + 1")
  list(GET module_lines ${name_index} module_name)
  string(STRIP "${module_name}" module_name)
  if (NOT module_name IN_LIST mocap_paraview_excluded)
    list(APPEND mocap_paraview_module_files "${module_file}")
    list(APPEND mocap_paraview_modules "${module_name}")
  endif ()
endforeach ()
set(MOCAP_PARAVIEW_MODULE_FILES ${mocap_paraview_module_files})
set(MOCAP_PARAVIEW_MODULES ${mocap_paraview_modules})

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  mocap_paraview_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS             ${mocap_paraview_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  AUTOLOAD            MocapVTK)
