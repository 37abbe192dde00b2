//VTK::System::Dec
#extension GL_ARB_explicit_attrib_location : require
// IBFV on a surface, the direction pass: per pixel, what an advection step needs (the planar
// mapper's directions texture, tfd::IBFVStepFieldAt of the screen vector tfd::IBFVScreenVector
// gives for the interpolated line tensor) and where the pixel's surface point was in the previous
// view. Off the surface the clear values stay: no direction, no motion.
//VTK::Output::Dec
layout(location = 0) out vec4 direction; // xy: advectionStep V_x / size; z: s with V_y = s V_x; w: cos^2
layout(location = 1) out vec4 motion;    // xy: (this pixel - the pixel it was in) / size
in vec3 tensor;
in vec3 previous;
uniform vec2 size;
uniform float advectionStep;

void main()
{
  float a = tensor.x, b = tensor.y, c = tensor.z;
  float r = sqrt((a - c) * (a - c) + 4.0 * b * b), trace = a + c;
  vec2 e = vec2(0.0);
  if (trace > 1e-12)
  {
    e = vec2(sqrt(max(0.5 * r * (r + a - c), 0.0)), sqrt(max(0.5 * r * (r - a + c), 0.0))) / trace;
    e.y = b < 0.0 ? -e.y : e.y;
  }
  float signX = e.x < 0.0 ? -1.0 : 1.0, signY = e.y < 0.0 ? -1.0 : 1.0;
  float norm2 = dot(e, e);
  direction = vec4(advectionStep * signX * e / size, signX * signY,
    norm2 > 0.0 ? e.x * e.x / norm2 : 0.5);
  motion = vec4(0.0);
  if (previous.z > 0.0)
  {
    vec2 from = floor(0.5 * (previous.xy / previous.z + 1.0) * size);
    motion.xy = (gl_FragCoord.xy - 0.5 - from) / size;
  }
}
