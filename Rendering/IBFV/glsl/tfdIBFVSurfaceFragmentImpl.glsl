//VTK::Light::Impl
  // IBFV: the lit colour times the picture the last step left in the images' blue channel.
  gl_FragData[0].rgb *= texture(ibfvImages, ibfvTCoord).b;
