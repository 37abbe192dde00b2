// DefaultDesign: the design `tfd demo` runs when given no input, in the spirit of paper 1's
// Fig. 10: two centers and two trisectors between them, with a regular element setting the
// direction far away. Total index 2 * (+1) + 2 * (-1/2) = +1.
#ifndef tfd_DefaultDesign_h
#define tfd_DefaultDesign_h

namespace tfd
{

/// The embedded default design, as design-file JSON (also in Data/Designs/default.json).
const char* DefaultDesignJSON();

} // namespace tfd

#endif
