//VTK::System::Dec
// One IBFV step of both images at once (paper 1, section V; Filters/Core/IBFV.h): I_x in the red
// channel is advected along V_x (eq. 3), I_y in green along V_y (eq. 4), each sampled backwards
// from where the field brings it and blended with the current noise pattern.
//VTK::Output::Dec
in vec2 texCoord;
uniform sampler2D images;     // rg: I_x, I_y of the previous step
uniform sampler2D directions; // xy: the eigenvector in pixels; z: cos^2 theta; w: inside
uniform sampler2D noise;      // the patterns stacked along y, nearest filtering
uniform vec2 size;            // the texture size in pixels
uniform float advectionStep;
uniform float blendAlpha;
uniform int noiseResolution;
uniform int noiseCellSize;
uniform int pattern;

// Bilinear sampling written out, in the CPU simulation's arithmetic, so that both paths give
// the same pictures (a texture unit's filtering weights may have only 8 bits).
vec2 Sample(vec2 at)
{
  ivec2 b = min(ivec2(at), ivec2(size) - 2);
  vec2 f = at - vec2(b);
  vec2 c00 = texelFetch(images, b, 0).rg;
  vec2 c10 = texelFetch(images, b + ivec2(1, 0), 0).rg;
  vec2 c01 = texelFetch(images, b + ivec2(0, 1), 0).rg;
  vec2 c11 = texelFetch(images, b + ivec2(1, 1), 0).rg;
  vec2 bottom = c00 + f.x * (c10 - c00);
  vec2 top = c01 + f.x * (c11 - c01);
  return bottom + f.y * (top - bottom);
}

void main()
{
  ivec2 p = ivec2(texCoord * size); // the texel this fragment writes
  vec2 e = texelFetch(directions, p, 0).xy;
  // The sign that makes the x (for V_x) or the y (for V_y) component non-negative.
  vec2 vx = e.x < 0.0 ? -e : e;
  vec2 vy = e.y < 0.0 ? -e : e;
  vec2 here = vec2(p);
  vec2 fromX = clamp(here - advectionStep * vx, vec2(0.0), size - 1.0);
  vec2 fromY = clamp(here - advectionStep * vy, vec2(0.0), size - 1.0);
  float ix = Sample(fromX).r;
  float iy = Sample(fromY).g;
  ivec2 texel = ivec2((p.x / noiseCellSize) % noiseResolution,
    (p.y / noiseCellSize) % noiseResolution + pattern * noiseResolution);
  float injected = blendAlpha * texelFetch(noise, texel, 0).r;
  gl_FragData[0] = vec4((1.0 - blendAlpha) * vec2(ix, iy) + injected, 0.0, 1.0);
}
