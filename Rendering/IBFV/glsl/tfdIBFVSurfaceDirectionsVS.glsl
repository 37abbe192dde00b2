//VTK::System::Dec
// IBFV on a surface, the direction pass (Filters/Core/IBFV/SurfaceIBFV.h): each vertex carries
// its screen line tensor M = k k^T (a, b, c), computed on the CPU for the current view, and its
// clip coordinates in the previous view, so that each pixel can fetch the images from where its
// surface point was.
in vec3 vertexMC;
in vec3 lineTensor;
uniform mat4 worldToClip;
uniform mat4 previousToClip;
out vec3 tensor;
out vec3 previous; // clip x, y, w in the previous view

void main()
{
  gl_Position = worldToClip * vec4(vertexMC, 1.0);
  tensor = lineTensor;
  vec4 p = previousToClip * vec4(vertexMC, 1.0);
  previous = p.xyw;
}
