//VTK::Light::Dec
// IBFV: the picture the last step drew.
in vec2 ibfvTCoord;
uniform sampler2D ibfvPicture;
