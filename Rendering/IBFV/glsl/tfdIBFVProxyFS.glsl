//VTK::System::Dec
// The proxy's colour: the surface's colour baked into a texture (rgb; alpha 1 on the field's
// domain, 0 off it) times the IBFV picture the last step left in the images' blue channel, times
// the material's factor. Without point colours on a rectangular domain there is
// nothing to bake and the lookup is skipped.
//VTK::Output::Dec
in vec2 texCoord;
uniform sampler2D images;
uniform sampler2D colours;
uniform vec3 colourFactor;
uniform bool baked; // false: no point colours and the domain is the whole rectangle

void main()
{
  vec3 c = vec3(1.0);
  if (baked)
  {
    vec4 t = texture(colours, texCoord);
    if (t.a < 0.5)
    {
      discard;
    }
    c = t.rgb;
  }
  gl_FragData[0] = vec4(colourFactor * c * texture(images, texCoord).b, 1.0);
}
