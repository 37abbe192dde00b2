//VTK::System::Dec
// IBFV on a surface, the direction pass (Filters/Core/IBFV/SurfaceIBFV.h): each vertex's unit
// tangent eigenvector e (a static buffer, uploaded once) becomes its screen line tensor
// M = k k^T (a, b, c) for the current view, k = J e / det(J J^T)^(1/4), J the Jacobian of the
// vertex's window position: tfd::ProjectLineField, the CPU path's projection, in GLSL, so that a
// change of view costs no projection on the CPU and no upload. The vertex also carries its clip
// coordinates in the previous view, so that each pixel can fetch the images from where its
// surface point was.
in vec3 vertexMC;
in vec3 eigenvector;
uniform mat4 worldToClip; // as GLSL sees it: the row-major matrix of tfd::IBFVView
uniform mat4 previousToClip;
uniform vec2 size;
out vec3 tensor;
out vec3 previous; // clip x, y, w in the previous view

void main()
{
  vec4 c = worldToClip * vec4(vertexMC, 1.0);
  gl_Position = c;
  tensor = vec3(0.0); // behind the camera, or a degenerate vertex (e = 0): no direction
  if (c.w > 0.0)
  {
    // Rows 0, 1 and 3 of the matrix's 3 x 3 part: the derivatives of clip x, y and w.
    vec3 px = vec3(worldToClip[0][0], worldToClip[1][0], worldToClip[2][0]);
    vec3 py = vec3(worldToClip[0][1], worldToClip[1][1], worldToClip[2][1]);
    vec3 pw = vec3(worldToClip[0][3], worldToClip[1][3], worldToClip[2][3]);
    vec3 jx = 0.5 * size.x * (px * c.w - c.x * pw) / (c.w * c.w);
    vec3 jy = 0.5 * size.y * (py * c.w - c.y * pw) / (c.w * c.w);
    float gxx = dot(jx, jx), gxy = dot(jx, jy), gyy = dot(jy, jy);
    float det = gxx * gyy - gxy * gxy;
    if (det > 0.0)
    {
      vec2 k = vec2(dot(jx, eigenvector), dot(jy, eigenvector)) / sqrt(sqrt(det));
      tensor = vec3(k.x * k.x, k.x * k.y, k.y * k.y);
    }
  }
  vec4 p = previousToClip * vec4(vertexMC, 1.0);
  previous = p.xyw;
}
