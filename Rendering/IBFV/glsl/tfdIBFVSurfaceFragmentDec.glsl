//VTK::Light::Dec
// IBFV: the two advected images and the blend weight cos^2 theta.
in vec2 ibfvTCoord;
uniform sampler2D ibfvImages;
uniform sampler2D ibfvDirections;
uniform float ibfvContrast;
