//VTK::System::Dec
// The proxy of the field's domain: one rectangle over the field's bounds, in the field's plane,
// through the actor's and the camera's matrices. Its texture coordinates are those of the IBFV
// textures, which cover the same bounds.
in vec4 ndCoordIn;  // the rectangle's corners in [-1, 1]^2
in vec2 texCoordIn; // the same corners in [0, 1]^2
uniform mat4 MCDCMatrix;
uniform vec4 bounds; // xmin, ymin, xmax, ymax
uniform float planeZ;
out vec2 texCoord;

void main()
{
  vec2 corner = mix(bounds.xy, bounds.zw, 0.5 * ndCoordIn.xy + 0.5);
  gl_Position = MCDCMatrix * vec4(corner, planeZ, 1.0);
  texCoord = texCoordIn;
}
