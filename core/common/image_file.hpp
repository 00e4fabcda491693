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

/// What readImageFile does with the file's bytes: the format from its signature
/// (imageFormatOf; any other format is refused), then its decoder. Returns an
/// empty Mat and sets `problem` ("empty file", "not a readable image (...)", a GIF
/// problem) when the bytes cannot be decoded. Images larger than
/// OPENCV_IO_MAX_IMAGE_PIXELS (GIF: that, or 2^28 when unset) are refused.
cv::Mat decodeImageFileBytes(const std::string& bytes, ImageReadMode mode, std::string& problem);

/// "PNG", "JPEG", "BMP", "TIFF", "PNM", "WebP" or "GIF" from the leading bytes; nullptr otherwise.
const char* imageFormatOf(const std::string& bytes);

/// Decodes a GIF held in memory (first frame only, transparent pixels get the
/// background colour). Returns an empty Mat and sets `problem` when the bytes
/// are not a readable GIF. Gray result when every palette entry used is gray.
cv::Mat decodeGif(const std::string& bytes, std::string& problem);

/// True when `bytes` start with the GIF signature ("GIF87a" / "GIF89a").
bool looksLikeGif(const std::string& bytes);

}  // namespace gw
