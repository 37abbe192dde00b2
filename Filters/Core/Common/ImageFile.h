// ImageFile: reading a reference image file (PNG, JPEG, TIFF, BMP, PNM, ... whatever OpenCV's
// image codecs take) into a pixel-frame raster (Raster.h: x right, y down).
#ifndef tfd_ImageFile_h
#define tfd_ImageFile_h

#include "Raster.h"

#include <string>

namespace tfd
{

/// The image's channels as stored: 1 (grey), 3 (R, G, B) or 4 (R, G, B, alpha), 8-bit values as
/// 0..255 and 16-bit ones as 0..65535. Throws tfd::Error naming the file when it cannot be
/// opened, is not an image, is truncated or corrupt, or is larger than 16384 x 16384.
Raster<float> ReadImageFile(const std::string& path);

} // namespace tfd

#endif
