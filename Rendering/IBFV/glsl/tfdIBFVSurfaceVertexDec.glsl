//VTK::PositionVC::Dec
// IBFV: where on the field's bounds a vertex lies, in texture coordinates.
uniform vec2 ibfvOrigin;
uniform vec2 ibfvExtent;
out vec2 ibfvTCoord;
