// GIF reading in core (common/image_file.hpp): known answers from GIFs written
// with giflib, errors naming the file, and a differential test against the
// tests' own reader on the MPEG-7 silhouettes.
#include "common/image_file.hpp"

#include <gif_lib.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "common/error.hpp"
#include "support/gif_reader.hpp"
#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// Writes `index` (8-bit palette indices) as a GIF with `palette` (RGB triples);
/// `interlaced`: rows in the four interlace passes; `second`: a second frame after it.
void writeGif(const std::string& path, const cv::Mat1b& index, const std::vector<GifColorType>& palette,
              bool interlaced = false, const cv::Mat1b& second = {}) {
  int err = 0;
  GifFileType* g = EGifOpenFileName(path.c_str(), false, &err);
  ASSERT_NE(g, nullptr);
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  for (int i = 0; i < 256; ++i)
    map->Colors[i] = i < static_cast<int>(palette.size()) ? palette[i] : GifColorType{};
  EGifPutScreenDesc(g, index.cols, index.rows, 8, 0, map);
  EGifPutImageDesc(g, 0, 0, index.cols, index.rows, interlaced, nullptr);
  static constexpr int kOffset[4] = {0, 4, 2, 1}, kStep[4] = {8, 8, 4, 2};
  for (int pass = 0; pass < (interlaced ? 4 : 1); ++pass)
    for (int v = interlaced ? kOffset[pass] : 0; v < index.rows; v += interlaced ? kStep[pass] : 1)
      EGifPutLine(g, const_cast<GifPixelType*>(index.ptr(v)), index.cols);
  if (!second.empty()) {
    EGifPutImageDesc(g, 0, 0, second.cols, second.rows, false, nullptr);
    for (int v = 0; v < second.rows; ++v)
      EGifPutLine(g, const_cast<GifPixelType*>(second.ptr(v)), second.cols);
  }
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

TEST(ImageFile, InterlacedGifReadsInRowOrder) {
  const std::string path = test::tempDir() + "/interlaced.gif";
  cv::Mat1b rows(37, 5);
  for (int v = 0; v < rows.rows; ++v) rows.row(v).setTo(v);  // index = row: any pass mix-up shows
  std::vector<GifColorType> gray(256);
  for (int i = 0; i < 256; ++i) gray[static_cast<std::size_t>(i)] = {uchar(i), uchar(i), uchar(i)};
  writeGif(path, rows, gray, true);
  const cv::Mat img = readImageFile(path);
  ASSERT_EQ(img.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(img, rows, cv::NORM_INF), 0.0);
}

TEST(ImageFile, OnlyTheFirstGifFrameIsReadAndHugeFramesAreRefused) {
  const std::string dir = test::tempDir(), two = dir + "/two.gif", big = dir + "/big.gif";
  cv::Mat1b later(40, 60, uchar(1));
  writeGif(two, rectangleIndices(), {{0, 0, 0}, {255, 255, 255}}, false, later);
  EXPECT_EQ(cv::countNonZero(readImageFile(two)), 30 * 20);  // frame 0, not the white frame 1
  // A frame larger than OPENCV_IO_MAX_IMAGE_PIXELS is refused before its raster is allocated.
  writeGif(big, cv::Mat1b(100, 100, uchar(1)), {{0, 0, 0}, {255, 255, 255}});
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4096", 1);
  std::string problem;
  const cv::Mat refused = decodeImageFileBytes(test::slurp(big), ImageReadMode::Gray8, problem);
  unsetenv("OPENCV_IO_MAX_IMAGE_PIXELS");
  EXPECT_TRUE(refused.empty());
  EXPECT_NE(problem.find("100x100"), std::string::npos) << problem;
  EXPECT_EQ(decodeImageFileBytes(test::slurp(big), ImageReadMode::Gray8, problem).size(), cv::Size(100, 100));
}

TEST(ImageFile, FormatsAreKnownBySignatureAndOthersRefused) {
  EXPECT_STREQ(imageFormatOf("\x89PNG\r\n\x1a\nrest"), "PNG");
  EXPECT_STREQ(imageFormatOf("\xff\xd8\xff\xe0"), "JPEG");
  EXPECT_STREQ(imageFormatOf("GIF89a..."), "GIF");
  EXPECT_STREQ(imageFormatOf("P5\n3 2\n255\n"), "PNM");
  EXPECT_STREQ(imageFormatOf(std::string("RIFF\0\0\0\0WEBPVP8 ", 16)), "WebP");
  EXPECT_STREQ(imageFormatOf(std::string("II*\0", 4)), "TIFF");
  EXPECT_EQ(imageFormatOf("DICM"), nullptr);
  EXPECT_EQ(imageFormatOf(std::string("\x76\x2f\x31\x01", 4)), nullptr);  // OpenEXR: not a format we read
  std::string problem;
  EXPECT_TRUE(decodeImageFileBytes("#?RADIANCE\n", ImageReadMode::Unchanged, problem).empty());
  EXPECT_NE(problem.find("not PNG, JPEG"), std::string::npos) << problem;
  // A PGM written by OpenCV decodes through the same path.
  cv::Mat1b img(3, 4, uchar(7));
  std::vector<uchar> pgm;
  ASSERT_TRUE(cv::imencode(".pgm", img, pgm));
  const cv::Mat back =
      decodeImageFileBytes(std::string(pgm.begin(), pgm.end()), ImageReadMode::Gray8, problem);
  ASSERT_EQ(back.size(), img.size()) << problem;
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

// Found by gw_fuzz_image: an image descriptor that giflib rejects without setting its error
// code; GifErrorString() then gives a null pointer, which the message once dereferenced.
TEST(ImageFile, GifFailureWithoutAnErrorCodeIsAMessageNotACrash) {
  const std::string bytes = std::string(
                                "\x47\x49\x46\x38\x39\x61\x18\x00\x10\x00\x80\x00\x00\x00\x00\x00\xff\xff\xff"
                                "\x2c\x00\x4d\x00\xce\x2b\x78\x83",
                                27) +
                            std::string(87, '\xec') +
                            std::string("\xbf\xbf\xbf\x37\x39\xde\x08\x4a\x09\x13\x26", 11);
  std::string problem;
  EXPECT_TRUE(decodeImageFileBytes(bytes, ImageReadMode::Gray8, problem).empty());
  EXPECT_NE(problem.find("GIF"), std::string::npos) << problem;
}

// Found by gw_fuzz_image: libpng allocates a chunk's declared length before reading it,
// so a 1 KB PNG whose chunk claimed ~300 MB made it allocate that much.
TEST(ImageFile, PngChunkLongerThanTheFileIsRefusedBeforeDecoding) {
  std::vector<uchar> png;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat1b(4, 6, uchar(9)), png));
  const std::string good(png.begin(), png.end());
  std::string problem;
  ASSERT_EQ(decodeImageFileBytes(good, ImageReadMode::Gray8, problem).size(), cv::Size(6, 4)) << problem;
  // A tEXt chunk claiming 0x6f74616c bytes inserted before IEND (the last 12 bytes).
  std::string bad = good;
  bad.insert(bad.size() - 12, std::string("\x6f\x74\x61\x6ctEXtdate", 12));
  EXPECT_TRUE(decodeImageFileBytes(bad, ImageReadMode::Gray8, problem).empty());
  EXPECT_NE(problem.find("truncated or corrupt PNG: a chunk at byte"), std::string::npos) << problem;
  EXPECT_NE(problem.find("claims 1869898092 bytes"), std::string::npos) << problem;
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
