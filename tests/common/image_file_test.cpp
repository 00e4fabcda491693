// GIF reading in core (common/image_file.hpp): known answers from GIFs written
// with giflib, errors naming the file, and a differential test against the
// tests' own reader on the MPEG-7 silhouettes.
#include "common/image_file.hpp"

#include <gif_lib.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "common/error.hpp"
#include "support/gif_reader.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// Writes `index` (8-bit palette indices) as a GIF with `palette` (RGB triples).
void writeGif(const std::string& path, const cv::Mat1b& index, const std::vector<GifColorType>& palette) {
  int err = 0;
  GifFileType* g = EGifOpenFileName(path.c_str(), false, &err);
  ASSERT_NE(g, nullptr);
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  for (int i = 0; i < 256; ++i)
    map->Colors[i] = i < static_cast<int>(palette.size()) ? palette[i] : GifColorType{};
  EGifPutScreenDesc(g, index.cols, index.rows, 8, 0, map);
  EGifPutImageDesc(g, 0, 0, index.cols, index.rows, false, nullptr);
  for (int v = 0; v < index.rows; ++v) EGifPutLine(g, const_cast<GifPixelType*>(index.ptr(v)), index.cols);
  EGifCloseFile(g, &err);
  GifFreeMapObject(map);
}

cv::Mat1b rectangleIndices() {
  cv::Mat1b m(40, 60, uchar(0));
  m(cv::Rect(10, 5, 30, 20)).setTo(1);
  return m;
}

TEST(ImageFile, GrayPaletteGifReadsAsOneChannelWithTheRectangle) {
  const std::string path = test::tempDir() + "/rect.gif";
  writeGif(path, rectangleIndices(), {{0, 0, 0}, {255, 255, 255}});
  const cv::Mat img = readImageFile(path);
  ASSERT_EQ(img.type(), CV_8UC1);
  EXPECT_EQ(img.size(), cv::Size(60, 40));
  EXPECT_EQ(cv::countNonZero(img), 30 * 20);
  EXPECT_EQ(img.at<uchar>(5, 10), 255);
  EXPECT_EQ(img.at<uchar>(4, 10), 0);
}

TEST(ImageFile, ColourPaletteGifReadsAsBgrAndGray8ConvertsIt) {
  const std::string path = test::tempDir() + "/red.gif";
  writeGif(path, rectangleIndices(), {{0, 0, 255}, {255, 0, 0}});  // blue background, red rectangle
  const cv::Mat img = readImageFile(path);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.at<cv::Vec3b>(10, 20), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
  const cv::Mat gray = readImageFile(path, ImageReadMode::Gray8);
  EXPECT_EQ(gray.type(), CV_8UC1);
}

TEST(ImageFile, BadFilesAreInputErrorsNamingTheFile) {
  const std::string dir = test::tempDir();
  const std::string trunc = dir + "/trunc.gif", junk = dir + "/junk.png", empty = dir + "/empty.gif";
  writeGif(trunc, rectangleIndices(), {{0, 0, 0}, {255, 255, 255}});
  std::filesystem::resize_file(trunc, 20);
  std::ofstream(junk) << "not an image at all";
  std::ofstream{empty};
  for (const std::string& p : {trunc, junk, empty, dir + "/missing.gif"}) {
    SCOPED_TRACE(p);
    try {
      readImageFile(p);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), p);
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos);
    }
  }
}

// Decoders run with stderr silenced; fd 2 is the process's, so decodes on several threads
// (grasp-cli search --jobs 2) must leave it where it was. A race here once sent the CLI's
// error lines to /dev/null for the rest of the run.
TEST(ImageFile, ConcurrentDecodesGiveStderrBack) {
  const std::string dir = test::tempDir(), junk = dir + "/junk.png";
  std::ofstream(junk) << "not an image at all";
  struct stat before {};
  ASSERT_EQ(::fstat(2, &before), 0);
  auto work = [&junk] {
    for (int i = 0; i < 300; ++i) EXPECT_THROW(readImageFile(junk), InputError);
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  struct stat after {};
  ASSERT_EQ(::fstat(2, &after), 0);
  EXPECT_EQ(after.st_dev, before.st_dev);
  EXPECT_EQ(after.st_ino, before.st_ino);
}

TEST(ImageFile, Mpeg7GifsMatchTheTestsReader) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/mpeg7";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no mpeg7 folder";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".gif" || ++n > 40) continue;
    SCOPED_TRACE(e.path().string());
    const cv::Mat1b ours = readImageFile(e.path().string(), ImageReadMode::Gray8);
    const cv::Mat1b ref = test::readGifGray(e.path().string());
    ASSERT_EQ(ours.size(), ref.size());
    EXPECT_EQ(cv::norm(ours, ref, cv::NORM_INF), 0.0);
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace gw
