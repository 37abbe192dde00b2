#include "ImageFile.h"

#include "Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

namespace tfd
{

Raster<float> ReadImageFile(const std::string& path)
{
  if (!std::ifstream(path, std::ios::binary).good())
  {
    throw Error("cannot open image " + path);
  }
  cv::Mat image;
  try
  {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  }
  catch (const cv::Exception& e)
  {
    throw Error("cannot read image " + path + ": " + e.what());
  }
  if (image.empty())
  {
    throw Error("cannot read image " + path + ": not an image file, or truncated or corrupt");
  }
  if (image.dims != 2 || image.rows > 16384 || image.cols > 16384)
  {
    throw Error("image " + path + " is larger than 16384 x 16384 pixels");
  }
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4)
  {
    throw Error("image " + path + " has " + std::to_string(channels) +
      " channels; 1, 3 or 4 are expected");
  }
  cv::Mat values;
  image.convertTo(values, CV_32F);
  Raster<float> out(image.cols, image.rows, channels);
  // OpenCV stores colour as B, G, R(, A).
  const int order[4] = { channels >= 3 ? 2 : 0, 1, 0, 3 };
  for (int y = 0; y < image.rows; ++y)
  {
    const float* row = values.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        out(x, y, c) = row[x * channels + order[c]];
      }
    }
  }
  return out;
}

} // namespace tfd
