# The ParaView plugin's tests, registered in the main build: each runs one pvbatch script in
# the ParaView chroot (ParaView/chroot). They skip, saying why, when the chroot or the plugin
# build is missing (CI makes both: .ci/run, Testing/run-tests.sh); the target paraview-plugin
# builds the plugin into build/paraview.
set(mocap_chroot_run "${PROJECT_SOURCE_DIR}/ParaView/chroot/run-in-chroot.sh")
set(mocap_plugin_build "${PROJECT_BINARY_DIR}/paraview")
add_custom_target(paraview-plugin
  COMMAND "${mocap_chroot_run}" --
    "${CMAKE_CURRENT_SOURCE_DIR}/build-plugin.sh" "${mocap_plugin_build}"
  COMMENT "Building the ParaView plugin in the ParaView chroot"
  USES_TERMINAL)

set(mocap_corpus_bind)
if (MOCAP_DATA_DIR)
  set(mocap_corpus_bind --bind-ro "${MOCAP_DATA_DIR}")
endif ()

function (mocap_add_paraview_test name)
  add_test(NAME "ParaView.${name}"
    COMMAND "${mocap_chroot_run}" ${mocap_corpus_bind} --
      "${CMAKE_CURRENT_SOURCE_DIR}/run-pvbatch.sh" "${mocap_plugin_build}"
      "${PROJECT_BINARY_DIR}/Testing/ParaView/${name}"
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/${name}.py" ${ARGN})
  set_tests_properties("ParaView.${name}" PROPERTIES
    LABELS paraview
    SKIP_RETURN_CODE 77
    TIMEOUT 600
    ENVIRONMENT "MOCAP_DATA_DIR=${MOCAP_DATA_DIR}")
endfunction ()

# The readers end in vtkMocapSkeleton (Filters/Temporal): without it the plugin has no
# working reader, and the tests say so instead of failing.
if (NOT EXISTS "${PROJECT_SOURCE_DIR}/Filters/Temporal/vtk.module")
  add_test(NAME ParaView.PluginNeedsFiltersTemporal
    COMMAND sh -c "echo 'SKIP: Filters/Temporal (vtkMocapSkeleton) is not in this tree'; exit 77")
  set_tests_properties(ParaView.PluginNeedsFiltersTemporal PROPERTIES
    LABELS paraview SKIP_RETURN_CODE 77)
  return ()
endif ()

mocap_add_paraview_test(TestMocapPluginProxies)
mocap_add_paraview_test(TestMocapBVHTake)
mocap_add_paraview_test(TestMocapC3DTake)
mocap_add_paraview_test(TestMocapReadersCorpus)
# The HDF5 reader needs a .h5 take (the corpus has none): the BVH sample through mocap-convert.
# Its folder is made here: on a fresh build no other test has made it before this one runs.
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/ParaView")
set(mocap_paraview_h5 "${PROJECT_BINARY_DIR}/Testing/ParaView/01_01.h5")
add_test(NAME ParaView.MakeHDF5Take
  COMMAND "$<TARGET_FILE:mocap-convert>"
    "${PROJECT_SOURCE_DIR}/Data/01_01.bvh" "${mocap_paraview_h5}")
set_tests_properties(ParaView.MakeHDF5Take PROPERTIES
  LABELS paraview FIXTURES_SETUP mocap_paraview_h5)
mocap_add_paraview_test(TestMocapKinematicsProxies "${mocap_paraview_h5}")
set_tests_properties(ParaView.TestMocapKinematicsProxies PROPERTIES
  FIXTURES_REQUIRED mocap_paraview_h5)
