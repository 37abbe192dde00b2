//VTK::Light::Impl
  // IBFV: the lit colour times the picture the last step drew.
  gl_FragData[0].rgb *= texture(ibfvPicture, ibfvTCoord).r;
