#pragma once
// Image files for every command and source: PNG, JPEG, BMP, TIFF, PNM, WebP
// through OpenCV's imgcodecs, GIF through giflib (OpenCV 4.6 has no GIF
// decoder; MPEG-7 silhouettes are GIFs). Every failure is an InputError whose
// message starts with the file path and says what is wrong (missing, empty,
// corrupt, unsupported); decoders' own complaints on stderr are silenced.
#include <opencv2/core.hpp>
#include <string>

namespace gw {

enum class ImageReadMode {
  Unchanged,  ///< as stored: 8/16-bit, 1/3/4 channels (GIF: gray if the palette is gray, else BGR)
  Gray8,      ///< 8-bit, 1 channel (colour -> BT.601 luma, 16-bit scaled by 1/256)
};

/// Reads the first frame of an image file. Throws InputError(path, problem).
cv::Mat readImageFile(const std::string& path, ImageReadMode mode = ImageReadMode::Unchanged);

/// Decodes a GIF held in memory (first frame, transparent pixels get the
/// background colour). Returns an empty Mat and sets `problem` when the bytes
/// are not a readable GIF. Gray result when every palette entry used is gray.
cv::Mat decodeGif(const std::string& bytes, std::string& problem);

/// True when `bytes` start with the GIF signature ("GIF87a" / "GIF89a").
bool looksLikeGif(const std::string& bytes);

}  // namespace gw
