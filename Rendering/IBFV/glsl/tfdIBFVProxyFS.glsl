//VTK::System::Dec
// The proxy's colour: the IBFV picture the last step drew (8 bits, one channel; the part of it
// over the bounds, without the margin around them) times the
// material's factor and, with BAKED defined, times the surface's colour baked into a texture
// (rgb; alpha 1 on the field's domain, 0 off it, where nothing is drawn). Without point colours
// on a rectangular domain there is nothing to bake, and the program without BAKED skips that
// lookup.
//VTK::Output::Dec
in vec2 texCoord;
uniform sampler2D picture;
uniform vec4 pictureWindow; // the bounds' part of the picture: offset (xy) and scale (zw)
uniform vec3 colourFactor;
#ifdef BAKED
uniform sampler2D colours;
#endif

void main()
{
  vec3 c = colourFactor;
#ifdef BAKED
  vec4 t = texture(colours, texCoord);
  if (t.a < 0.5)
  {
    discard;
  }
  c *= t.rgb;
#endif
  gl_FragData[0] = vec4(c * texture(picture, pictureWindow.xy + texCoord * pictureWindow.zw).r, 1.0);
}
