// Real corrupt and truncated image files (PNG, JPEG, BMP, GIF) through the
// product's image loader (SingleImageSource, core/sources) and the perception:
// either the loader refuses the file with an InputError naming it, or what it
// decoded goes through perceive() without throwing. Arbitrary pixel content of
// every Mat type goes through perceive() too.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/error.hpp"
#include "perception/perception.hpp"
#include "sources/image_sources.hpp"

namespace gw {
namespace {

namespace fs = std::filesystem;

std::string encoded(const char* ext) {
  cv::Mat1b img(120, 160, uchar(200));
  cv::circle(img, {80, 60}, 30, cv::Scalar(40), cv::FILLED);
  std::vector<uchar> buf;
  EXPECT_TRUE(cv::imencode(ext, img, buf)) << ext;
  return {buf.begin(), buf.end()};
}

/// A GIF header, logical screen and image descriptor, then a broken LZW stream:
/// written by hand (OpenCV cannot write GIF).
std::string brokenGif() {
  std::string g = "GIF89a";
  g += std::string("\x10\x00\x10\x00\x80\x00\x00", 7);               // 16x16, global colour table of 2
  g += std::string("\x00\x00\x00\xff\xff\xff", 6);                   // black, white
  g += std::string("\x2c\x00\x00\x00\x00\x10\x00\x10\x00\x00", 10);  // image descriptor
  g += std::string("\x02\x05\xff\xff\xff\xff\xff", 7);               // code size 2, garbage data
  return g;                                                          // no terminator
}

struct CorruptFile {
  std::string name;  ///< file name (its extension matters to nobody but the reader)
  std::string bytes;
  bool must_fail;  ///< nothing decodable in it: the loader must refuse it
};

std::vector<CorruptFile> corruptFiles() {
  std::vector<CorruptFile> v;
  std::mt19937 rng(11);
  for (const char* ext : {".png", ".jpg", ".bmp"}) {
    const std::string ok = encoded(ext);
    const std::string stem = std::string("image") + (ext + 1);
    v.push_back({stem + "_empty" + ext, "", true});
    v.push_back({stem + "_magic_only" + ext, ok.substr(0, 8), true});
    for (double keep : {0.05, 0.3, 0.6, 0.95})
      v.push_back({stem + "_truncated_" + std::to_string(static_cast<int>(keep * 100)) + ext,
                   ok.substr(0, static_cast<std::size_t>(keep * static_cast<double>(ok.size()))), false});
    for (int k = 0; k < 4; ++k) {  // random byte flips after the first 8 bytes
      std::string b = ok;
      std::uniform_int_distribution<std::size_t> at(8, b.size() - 1);
      for (int n = 0; n < 1 + 8 * k; ++n) b[at(rng)] = static_cast<char>(rng());
      v.push_back({stem + "_flipped_" + std::to_string(k) + ext, b, false});
    }
  }
  v.push_back({"broken.gif", brokenGif(), true});
  v.push_back({"truncated.gif", brokenGif().substr(0, 13), true});
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng());
  v.push_back({"noise.png", noise, true});
  v.push_back({"text.jpg", "this is not an image\n", true});
  return v;
}

TEST(ImageFiles, CorruptFileContentNeverCrashes) {
  const fs::path dir = fs::temp_directory_path() / ("gw_corrupt_images_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int refused = 0, decoded = 0;
  for (const CorruptFile& f : corruptFiles()) {
    SCOPED_TRACE(f.name);
    const std::string path = (dir / f.name).string();
    std::ofstream(path, std::ios::binary).write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
    try {
      SingleImageSource src(path);
      const auto frame = src.next();
      ASSERT_TRUE(frame.has_value());
      ASSERT_FALSE(frame->left.empty());
      EXPECT_FALSE(f.must_fail) << "decoded a file with nothing decodable in it";
      PerceptionResult r;
      EXPECT_NO_THROW(r = perceive(frame->left));
      EXPECT_FALSE(r.message.empty());
      ++decoded;
    } catch (const InputError& e) {
      // A clear error: it names the file and says what is wrong with it.
      EXPECT_EQ(e.path(), path);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot read image"), std::string::npos) << e.what();
      ++refused;
    }
  }
  std::cout << refused << " corrupt files refused, " << decoded << " partly decoded and perceived\n";
  EXPECT_GE(refused, 10);  // at least the files with nothing decodable in them
  fs::remove_all(dir);
}

TEST(ImageFiles, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/folder/frame.png";
  try {
    SingleImageSource src(path);
    ADD_FAILURE() << "a missing file was loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(ImageFiles, ArbitraryPixelContentNeverCrashes) {
  cv::RNG rng(5);
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_32FC1, CV_8UC2}) {
    SCOPED_TRACE(type);
    cv::Mat m(37, 53, type);
    rng.fill(m, cv::RNG::UNIFORM, 0, 255);
    PerceptionResult r;
    EXPECT_NO_THROW(r = perceive(m));
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.image_size, m.size());
  }
}

}  // namespace
}  // namespace gw
