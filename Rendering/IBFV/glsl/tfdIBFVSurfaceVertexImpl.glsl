//VTK::PositionVC::Impl
  ibfvTCoord = (vertexMC.xy - ibfvOrigin) / ibfvExtent;
