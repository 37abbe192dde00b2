//VTK::System::Dec
#extension GL_ARB_explicit_attrib_location : require
// One IBFV step of both images at once (paper 1, section V; Filters/Core/IBFV.h): I_x in the red
// channel is advected along V_x (eq. 3), I_y in green along V_y (eq. 4), each sampled backwards
// from where the field brings it and blended with the current noise pattern. The second target
// gets the picture, I = I_x cos^2 theta + I_y sin^2 theta stretched about the brightness, in 8
// bits, so that drawing the surface takes one cheap lookup.
//VTK::Output::Dec
layout(location = 0) out vec4 next;    // rg: I_x, I_y after the step
layout(location = 1) out vec4 picture; // r: their picture
in vec2 texCoord;
uniform sampler2D images;     // rg: I_x, I_y of the previous step; linear, clamped to the edge
uniform sampler2D directions; // xy: advectionStep V_x / size; z: s with V_y = s V_x; w: cos^2 theta
uniform sampler3D noise;      // pattern k in slice k; nearest filtering, repeating in x and y
uniform float blendAlpha;
uniform vec2 noiseScale;      // size / (noise cell size * noise resolution)
uniform float pattern;        // the slice's centre, (k + 1/2) / number of patterns
uniform float contrast;
uniform float brightness;

void main()
{
  vec4 d = texelFetch(directions, ivec2(gl_FragCoord.xy), 0);
  // Where V_y = V_x one lookup serves both images.
  vec2 from = texture(images, texCoord - d.xy).rg;
  if (d.z < 0.0)
  {
    from.g = texture(images, texCoord + d.xy).g;
  }
  // Texel (p / cell) mod resolution of the pattern, without integer division (slow on CPU
  // rasterizers): the fragment's centre lies half a pixel inside its noise cell.
  float injected = blendAlpha * texture(noise, vec3(texCoord * noiseScale, pattern)).r;
  vec2 value = (1.0 - blendAlpha) * from + injected;
  next = vec4(value, 0.0, 1.0);
  float grey = mix(value.g, value.r, d.w);
  picture = vec4(clamp(brightness + contrast * (grey - 0.5), 0.0, 1.0));
}
