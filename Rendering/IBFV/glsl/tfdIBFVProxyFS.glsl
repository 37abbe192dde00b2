//VTK::System::Dec
// The proxy's colour: the surface's colour baked into a texture (rgb; alpha 1 on the field's
// domain, 0 off it) times the IBFV picture the last step left in the images' blue channel, times
// the material's factor.
//VTK::Output::Dec
in vec2 texCoord;
uniform sampler2D images;
uniform sampler2D colours;
uniform vec3 colourFactor;

void main()
{
  vec4 c = texture(colours, texCoord);
  if (c.a < 0.5)
  {
    discard;
  }
  gl_FragData[0] = vec4(colourFactor * c.rgb * texture(images, texCoord).b, 1.0);
}
