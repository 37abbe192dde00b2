//VTK::Light::Impl
  {
    // I = I_x cos^2 theta + I_y sin^2 theta, stretched about mid-grey, times the lit colour.
    vec2 ibfvI = texture(ibfvImages, ibfvTCoord).rg;
    float ibfvW = texture(ibfvDirections, ibfvTCoord).z;
    float ibfvValue = mix(ibfvI.g, ibfvI.r, ibfvW);
    ibfvValue = clamp(0.5 + ibfvContrast * (ibfvValue - 0.5), 0.0, 1.0);
    gl_FragData[0].rgb *= ibfvValue;
  }
