set(classes
  tfdIBFVImage
  tfdIBFVMapper)

# The GLSL sources become C++ strings at build time.
set(shader_files
  glsl/tfdIBFVAdvectFS.glsl
  glsl/tfdIBFVProxyFS.glsl
  glsl/tfdIBFVProxyVS.glsl
  glsl/tfdIBFVSurfaceAdvectFS.glsl
  glsl/tfdIBFVSurfaceDirectionsFS.glsl
  glsl/tfdIBFVSurfaceDirectionsVS.glsl
  glsl/tfdIBFVSurfaceStepVS.glsl
  glsl/tfdIBFVSurfaceScreenFragmentDec.glsl
  glsl/tfdIBFVSurfaceScreenFragmentImpl.glsl
  glsl/tfdIBFVSurfaceFragmentDec.glsl
  glsl/tfdIBFVSurfaceFragmentImpl.glsl
  glsl/tfdIBFVSurfaceVertexDec.glsl
  glsl/tfdIBFVSurfaceVertexImpl.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(TFD::RenderingIBFV
  CLASSES ${classes}
  SOURCES ${shader_sources} tfdIBFVSurfacePass.cxx
  PRIVATE_HEADERS tfdIBFVParameters.h tfdIBFVSurfacePass.h ${shader_headers})
vtk_module_link(TFD::RenderingIBFV PUBLIC TFD::CoreIBFV)
