# Every public VTK class of every module, importable as `mocapvtk` next to `import vtk`.
# Debian's /usr/bin/python3 looks in <prefix>/lib/python3.X/dist-packages.
set(MOCAP_PYTHON_DESTINATION
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the mocapvtk Python package goes, relative to the prefix")
mark_as_advanced(MOCAP_PYTHON_DESTINATION)

vtk_module_wrap_python(
  MODULES             ${mocap_modules}
  TARGET              MocapVTK::Python
  PYTHON_PACKAGE      "mocapvtk"
  MODULE_DESTINATION  "${MOCAP_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/MocapVTK"
  INSTALL_EXPORT      MocapVTKPython
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)

# mocapvtk/__init__.py imports every wrapped module, so `import mocapvtk` gives all classes.
set(mocap_python_imports "")
foreach (mocap_module IN LISTS mocap_modules)
  # LIBRARY_NAME is the module name without "::" (MocapVTK::IOBVH -> MocapVTKIOBVH) by the
  # convention every vtk.module here follows.
  string(REPLACE "::" "" mocap_library "${mocap_module}")
  string(APPEND mocap_python_imports "from .${mocap_library} import *  # noqa: F401,F403\n")
endforeach ()
set(mocap_python_init
  "${PROJECT_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}/mocapvtk/__init__.py")
configure_file(__init__.py.in "${mocap_python_init}" @ONLY)
install(FILES "${mocap_python_init}" DESTINATION "${MOCAP_PYTHON_DESTINATION}/mocapvtk")

# build/mocapvtk-env.sh: source it to use the build tree from Python and the shell.
file(WRITE "${PROJECT_BINARY_DIR}/mocapvtk-env.sh"
  "# source this file to use MocapVTK from the build tree\n"
  "export PYTHONPATH=\"${PROJECT_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION}\${PYTHONPATH:+:\$PYTHONPATH}\"\n"
  "export PATH=\"${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}:\$PATH\"\n")
