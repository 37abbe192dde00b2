//VTK::Light::Dec
// IBFV on a surface: the picture the last step drew, over the renderer's viewport.
uniform sampler2D ibfvPicture;
uniform vec4 ibfvViewport; // x, y, width, height in window pixels
