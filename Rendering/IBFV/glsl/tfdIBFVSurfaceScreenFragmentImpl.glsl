//VTK::Light::Impl
  // IBFV on a surface: the shaded colour times the screen-space picture at this pixel.
  gl_FragData[0].rgb *= texture(ibfvPicture, (gl_FragCoord.xy - ibfvViewport.xy) / ibfvViewport.zw).r;
