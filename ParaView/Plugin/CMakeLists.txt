paraview_add_plugin(MocapVTK
  VERSION             "${PROJECT_VERSION}"
  MODULES             ${MOCAP_PARAVIEW_MODULES}
  MODULE_FILES        ${MOCAP_PARAVIEW_MODULE_FILES}
  SERVER_MANAGER_XML  MocapReaders.xml MocapFilters.xml
  XML_DOCUMENTATION   OFF)
