//VTK::System::Dec
#extension GL_ARB_explicit_attrib_location : require
// IBFV on a surface, one step of both images in screen space (Filters/Core/IBFV/SurfaceIBFV.h):
// as the planar step (tfdIBFVAdvectFS.glsl), from the pixel itself, or, in the program built with
// CARRY (the first step after a change of view), from the pixel the surface point was in. Two
// programs rather than a uniform: a still view's step then never fetches the motion texture.
//TFD::Carry::Dec
//VTK::Output::Dec
layout(location = 0) out vec4 next;    // rg: I_x, I_y after the step
layout(location = 1) out vec4 picture; // r: their picture
in vec2 texCoord;
uniform sampler2D images;
uniform sampler2D directions;
#ifdef CARRY
uniform sampler2D motion;
#endif
uniform sampler3D noise;
uniform float blendAlpha;
uniform vec2 noiseScale;
uniform float pattern;
uniform float contrast;

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 d = texelFetch(directions, pixel, 0);
#ifdef CARRY
  vec2 base = texCoord - texelFetch(motion, pixel, 0).xy;
#else
  vec2 base = texCoord;
#endif
  vec2 from = texture(images, base - d.xy).rg;
  if (d.z < 0.0)
  {
    from.g = texture(images, base + d.xy).g;
  }
  float injected = blendAlpha * texture(noise, vec3(texCoord * noiseScale, pattern)).r;
  vec2 value = (1.0 - blendAlpha) * from + injected;
  next = vec4(value, 0.0, 1.0);
  float grey = mix(value.g, value.r, d.w);
  picture = vec4(clamp(0.5 + contrast * (grey - 0.5), 0.0, 1.0));
}
