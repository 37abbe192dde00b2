// Raster: an image in pixel coordinates as an image editor shows them: x to the right, y down,
// pixel (x, y) has its centre at the integer point (x, y), (0, 0) is the top-left pixel.
#ifndef tfd_Raster_h
#define tfd_Raster_h

#include <cstddef>
#include <vector>

namespace tfd
{

/// A raster in pixel coordinates: channel c of pixel (x, y) is data[(y * width + x) * channels + c].
template <typename T>
struct Raster
{
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Raster() = default;
  Raster(int w, int h, int c = 1, T fill = T())
    : width(w)
    , height(h)
    , channels(c)
    , data(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c),
        fill)
  {
  }
  std::size_t Index(int x, int y, int c = 0) const
  {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
             static_cast<std::size_t>(x)) *
      static_cast<std::size_t>(channels) +
      static_cast<std::size_t>(c);
  }
  T& operator()(int x, int y, int c = 0) { return data[Index(x, y, c)]; }
  const T& operator()(int x, int y, int c = 0) const { return data[Index(x, y, c)]; }
};

} // namespace tfd

#endif
