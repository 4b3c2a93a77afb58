// The image decoders against OpenCV's as the oracle: PNG (libpng) and Netpbm (our own) are read
// as cv::imdecode reads them, in every layout OpenCV writes; JPEG and BMP go through the OpenCV
// plugin. Errors are one message, with nothing of libpng's on stderr.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <fstream>
#include <random>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/image.hpp"
#include "support/scratch_dir.hpp"

namespace cganrrt::core {
namespace {

std::string encoded(const cv::Mat& image, const std::string& extension,
                    const std::vector<int>& params = {}) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes, params)) << extension;
  return {bytes.begin(), bytes.end()};
}

cv::Mat random_image(int type, int w, int h, unsigned seed) {
  cv::Mat m(h, w, type);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
  return m;
}

// What OpenCV reads as colour, as RGB bytes.
std::vector<std::uint8_t> opencv_rgb(const std::string& bytes) {
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  const cv::Mat bgr = cv::imdecode(raw, cv::IMREAD_COLOR);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return {rgb.data, rgb.data + rgb.total() * 3};
}

struct Case {
  const char* name;
  int type;
  const char* extension;
  std::vector<int> params;
};

TEST(ImageCodecs, DecodeAsOpenCvDoesInEveryLayoutItWrites) {
  const std::vector<Case> cases = {
      {"grey png", CV_8UC1, ".png", {}},
      {"rgb png", CV_8UC3, ".png", {}},
      {"rgba png", CV_8UC4, ".png", {}},
      {"16-bit grey png", CV_16UC1, ".png", {}},
      {"16-bit rgb png", CV_16UC3, ".png", {}},
      {"binary pgm", CV_8UC1, ".pgm", {}},
      {"ascii pgm", CV_8UC1, ".pgm", {cv::IMWRITE_PXM_BINARY, 0}},
      {"binary ppm", CV_8UC3, ".ppm", {}},
      {"ascii ppm", CV_8UC3, ".ppm", {cv::IMWRITE_PXM_BINARY, 0}},
      {"16-bit pgm", CV_16UC1, ".pgm", {}},
      {"bmp", CV_8UC3, ".bmp", {}},
      {"grey bmp", CV_8UC1, ".bmp", {}},
      {"jpeg", CV_8UC3, ".jpg", {}},
  };
  unsigned seed = 1;
  for (const Case& c : cases) {
    for (const auto& [w, h] : {std::pair{1, 1}, std::pair{13, 7}, std::pair{64, 33}}) {
      const std::string bytes = encoded(random_image(c.type, w, h, seed++), c.extension, c.params);
      const RgbImage ours = decode_rgb_image(bytes, c.name);
      ASSERT_EQ(ours.width, w) << c.name;
      ASSERT_EQ(ours.height, h) << c.name;
      EXPECT_EQ(ours.pixels, opencv_rgb(bytes)) << c.name << " " << w << "x" << h;
    }
  }
}

TEST(ImageCodecs, PbmIsBlackOnWhite) {
  const RgbImage ascii = decode_rgb_image("P1\n# c\n3 2\n1 0 1\n0 1 0\n", "a.pbm");
  const RgbImage binary = decode_rgb_image(std::string("P4\n3 2\n\xa0\x40", 10), "b.pbm");
  for (const RgbImage* image : {&ascii, &binary}) {
    ASSERT_EQ(image->width, 3);
    EXPECT_EQ(image->at(0, 0), (Rgb{0, 0, 0}));
    EXPECT_EQ(image->at(1, 0), (Rgb{255, 255, 255}));
    EXPECT_EQ(image->at(1, 1), (Rgb{0, 0, 0}));
  }
}

TEST(ImageCodecs, PngRoundTripsExactly) {
  const testing::ScratchDir scratch{"cganrrt_image_codecs"};
  RgbImage image(17, 9);
  std::mt19937 rng(3);
  for (std::uint8_t& p : image.pixels) p = static_cast<std::uint8_t>(rng());
  save_png(scratch.path("rgb.png"), image);
  EXPECT_EQ(load_rgb_image(scratch.path("rgb.png")).pixels, image.pixels);
  EXPECT_EQ(encode_png(image), encode_png(image));
  std::vector<std::uint8_t> grey(17 * 9);
  for (std::uint8_t& p : grey) p = static_cast<std::uint8_t>(rng());
  save_gray_png(scratch.path("grey.png"), 17, 9, grey);
  const Grid<std::uint8_t> back = load_gray8_image(scratch.path("grey.png"));
  EXPECT_EQ(std::vector<std::uint8_t>(back.data(), back.data() + back.size()), grey);
}

TEST(ImageCodecs, GreyReaderRefusesColourAndSixteenBits) {
  const testing::ScratchDir scratch{"cganrrt_image_codecs"};
  const auto error_of = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(scratch.path(name), std::ios::binary) << bytes;
    try {
      load_gray8_image(scratch.path(name));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("c.png", encoded(random_image(CV_8UC3, 4, 4, 1), ".png")).find("colour"),
            std::string::npos);
  EXPECT_NE(error_of("d.png", encoded(random_image(CV_16UC1, 4, 4, 1), ".png")).find("16-bit"),
            std::string::npos);
  EXPECT_NE(error_of("c.ppm", encoded(random_image(CV_8UC3, 4, 4, 1), ".ppm")).find("colour"),
            std::string::npos);
  EXPECT_NE(error_of("d.pgm", encoded(random_image(CV_16UC1, 4, 4, 1), ".pgm")).find("16-bit"),
            std::string::npos);
  const std::string grey = encoded(random_image(CV_8UC1, 4, 4, 1), ".pgm");
  EXPECT_EQ(error_of("g.pgm", grey), "no error");
}

TEST(ImageCodecs, TruncatedImagesAreOneMessageWithNothingOnStderr) {
  const std::string png = encoded(random_image(CV_8UC3, 32, 32, 5), ".png");
  const std::string pgm = encoded(random_image(CV_8UC1, 32, 32, 5), ".pgm");
  for (const std::string& bytes : {png, pgm}) {
    ::testing::internal::CaptureStderr();
    std::string error = "no error";
    try {
      decode_rgb_image(bytes.substr(0, bytes.size() / 2), "cut");
    } catch (const InputError& e) {
      error = e.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(error.rfind("cut: not a readable image: ", 0), 0u) << error;
  }
}

}  // namespace
}  // namespace cganrrt::core
