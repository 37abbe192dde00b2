//VTK::System::Dec
// IBFV on a surface, the steps' full-screen quad (vtkOpenGLQuadHelper's attributes) on the far
// plane: with the direction pass's depth buffer and GL_GREATER, only the pixels the surface
// covers are stepped (the CPU path skips the same pixels), the rest never reach the fragment
// shader.
in vec4 ndCoordIn;
in vec2 texCoordIn;
out vec2 texCoord;

void main()
{
  gl_Position = vec4(ndCoordIn.xy, 1.0, 1.0);
  texCoord = texCoordIn;
}
