# One server-manager XML per filter (xmls/), the VTK modules themselves unaware of ParaView.
set(tfd_module_dirs
  Filters/Common Filters/Surface Filters/Design Filters/Topology Filters/Editing
  Filters/LineSingularity Filters/Painterly Rendering/IBFV)
set(tfd_module_files)
set(tfd_modules)
foreach (dir IN LISTS tfd_module_dirs)
  list(APPEND tfd_module_files "${PROJECT_SOURCE_DIR}/${dir}/vtk.module")
endforeach ()
file(GLOB tfd_xmls CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/xmls/*.xml")

paraview_add_plugin(TFD
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULE_FILES ${tfd_module_files}
  MODULES TFD::FiltersCommon TFD::FiltersSurface TFD::FiltersDesign TFD::FiltersTopology
    TFD::FiltersEditing TFD::FiltersLineSingularity TFD::FiltersPainterly TFD::RenderingIBFV
  MODULE_ARGS
    HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/tfd-paraview"
    CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/TFDParaView"
    HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/TFDParaView"
  SERVER_MANAGER_XML ${tfd_xmls}
  XML_DOCUMENTATION OFF)
