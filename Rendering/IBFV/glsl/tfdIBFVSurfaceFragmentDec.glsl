//VTK::Light::Dec
// IBFV: the advected images, their picture in the blue channel.
in vec2 ibfvTCoord;
uniform sampler2D ibfvImages;
