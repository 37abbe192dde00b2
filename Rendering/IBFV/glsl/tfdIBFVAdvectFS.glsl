//VTK::System::Dec
// One IBFV step of both images at once (paper 1, section V; Filters/Core/IBFV.h): I_x in the red
// channel is advected along V_x (eq. 3), I_y in green along V_y (eq. 4), each sampled backwards
// from where the field brings it and blended with the current noise pattern. Blue gets the
// picture, I = I_x cos^2 theta + I_y sin^2 theta stretched about mid-grey, so that drawing the
// surface takes one texture lookup.
//VTK::Output::Dec
in vec2 texCoord;
uniform sampler2D images;     // rg: I_x, I_y of the previous step (b: their picture), linear
uniform sampler2D directions; // xy: the eigenvector in pixels; z: cos^2 theta; w: inside
uniform sampler3D noise;      // pattern k in slice k; nearest filtering, repeating in x and y
uniform vec2 size;            // the texture size in pixels
uniform float advectionStep;
uniform float blendAlpha;
uniform vec2 noiseScale;      // size / (noise cell size * noise resolution)
uniform float pattern;        // the slice's centre, (k + 1/2) / number of patterns
uniform float contrast;

void main()
{
  ivec2 p = ivec2(texCoord * size); // the texel this fragment writes
  vec4 d = texelFetch(directions, p, 0);
  vec2 e = d.xy;
  // The sign that makes the x (for V_x) or the y (for V_y) component non-negative.
  vec2 vx = e.x < 0.0 ? -e : e;
  vec2 vy = e.y < 0.0 ? -e : e;
  vec2 here = vec2(p);
  vec2 fromX = clamp(here - advectionStep * vx, vec2(0.0), size - 1.0);
  vec2 fromY = clamp(here - advectionStep * vy, vec2(0.0), size - 1.0);
  // Where both components have the same sign V_x = V_y, and one lookup serves both images.
  vec2 from = texture(images, (fromX + 0.5) / size).rg;
  float ix = from.r;
  float iy = from.g;
  if ((e.x < 0.0) != (e.y < 0.0))
  {
    iy = texture(images, (fromY + 0.5) / size).g;
  }
  // Texel (p / cell) mod resolution of the pattern, without integer division (slow on CPU
  // rasterizers): the fragment's centre lies half a pixel inside its noise cell.
  float injected = blendAlpha * texture(noise, vec3(texCoord * noiseScale, pattern)).r;
  vec2 next = (1.0 - blendAlpha) * vec2(ix, iy) + injected;
  float value = next.x * d.z + next.y * (1.0 - d.z);
  gl_FragData[0] = vec4(next, clamp(0.5 + contrast * (value - 0.5), 0.0, 1.0), 1.0);
}
