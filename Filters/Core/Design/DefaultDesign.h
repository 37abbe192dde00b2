// DefaultDesign: the design `tfd demo` runs when given no input, in the spirit of paper 1's
// Fig. 10: two centers and two trisectors between them, with a regular element setting the
// direction far away. Total index 2 * (+1) + 2 * (-1/2) = +1.
#ifndef tfd_DefaultDesign_h
#define tfd_DefaultDesign_h

namespace tfd
{

/// The embedded default design, as design-file JSON (also in Data/Designs/default.json).
const char* DefaultDesignJSON();

/// The embedded surface design `tfd demo --surface` runs (Data/Designs/sphere.json): paper 1's
/// Fig. 11, six centers at the axis points of the unit sphere, on "sphere.off", the icosphere
/// the demo writes beside it.
const char* DefaultSurfaceDesignJSON();

} // namespace tfd

#endif
