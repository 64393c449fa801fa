#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <focal/core/error.h>
#include <focal/frame/metrics.h>
#include <focal/io/image_io.h>

#include "support/image_asserts.h"
#include "support/test_data.h"

namespace focal {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

/// Straight 8-bit sRGB codes with varied alpha, as a premultiplied linear image.
Image codes_with_alpha(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int a = (x * 37 + y * 11) % 256;
      const float alpha = static_cast<float>(a) / 255.0f;
      glm::vec4 p(0.0f, 0.0f, 0.0f, alpha);
      if (a > 0)
        for (int c = 0; c < 3; ++c)
          p[c] = srgb8_to_linear(static_cast<std::uint8_t>((x * 13 + y * 5 + c * 70) % 256)) * alpha;
      image.at(x, y) = p;
    }
  return image;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(ImageIo, PngRoundTripIsExactIn8Bit) {
  const auto dir = test::temp_dir("png");
  const Image image = codes_with_alpha(37, 19);
  write_png((dir / "a.png").string(), image);
  const Image back = read_image((dir / "a.png").string());
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 19);
  EXPECT_EQ(to_srgb8_rgba(back).data, to_srgb8_rgba(image).data);
}

TEST(ImageIo, PngOfArbitraryLinearImageReadsBackToTheSameMetrics) {
  const auto dir = test::temp_dir("png");
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.2f);
  Image image(20, 10, glm::vec4(1.0f));
  for (auto& p : image.pixels) p = glm::vec4(u(rng), u(rng), u(rng), 1.0f);
  write_image((dir / "b.PNG").string(), image);
  EXPECT_EQ(psnr_db(image, read_image((dir / "b.PNG").string())), std::numeric_limits<double>::infinity());
}

TEST(ImageIo, PngCarriesSrgbChunk) {
  const auto dir = test::temp_dir("png");
  write_png((dir / "c.png").string(), Image(4, 4, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NE(slurp(dir / "c.png").find("sRGB"), std::string::npos);
}

TEST(ImageIo, ExrRoundTripIsExactInFloat) {
  const auto dir = test::temp_dir("exr");
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 4.0f);
  Image image(23, 11);
  for (auto& p : image.pixels) {
    const float a = std::min(u(rng) / 4.0f, 1.0f);
    p = glm::vec4(u(rng) * a, u(rng) * a, u(rng) * a, a);
  }
  write_image((dir / "a.exr").string(), image);
  const Image back = read_image((dir / "a.exr").string());
  ASSERT_EQ(back.width, 23);
  ASSERT_EQ(back.height, 11);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) ASSERT_EQ(back.pixels[i], image.pixels[i]) << "pixel " << i;
}

TEST(ImageIo, ExrWithoutAlphaReadsOpaque) {
  const auto dir = test::temp_dir("exr");
  const std::string path = (dir / "rgb.exr").string();
  {
    Imf::Header header(2, 2);
    for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    std::vector<float> rgb(12, 0.25f);
    Imf::FrameBuffer frame;
    for (int c = 0; c < 3; ++c)
      frame.insert(std::string(1, "RGB"[c]), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rgb.data() + c),
                                                        3 * sizeof(float), 6 * sizeof(float)));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(2);
  }
  const Image back = read_image(path);
  EXPECT_EQ(back.at(1, 1), glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
}

TEST(ImageIo, WriteIntoMissingFolderFailsAndLeavesNoFile) {
  const auto dir = test::temp_dir("atomic");
  for (const char* name : {"missing/x.png", "missing/x.exr"}) {
    const fs::path path = dir / name;
    const std::string what = error_of([&] { write_image(path.string(), Image(4, 4)); });
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(ImageIo, WriteReplacesFileAndLeavesNoTemporary) {
  const auto dir = test::temp_dir("atomic");
  const std::string path = (dir / "out.png").string();
  write_png(path, Image(8, 8, glm::vec4(1.0f)));
  write_png(path, Image(3, 2, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_EQ(read_image(path).width, 3);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(ImageIo, CorruptPngIsClearError) {
  const auto dir = test::temp_dir("corrupt");
  const fs::path garbage = dir / "garbage.png";
  spit(garbage, "this is not a PNG file at all");
  std::string what = error_of([&] { read_image(garbage.string()); });
  EXPECT_NE(what.find(garbage.string()), std::string::npos) << what;
  EXPECT_NE(what.find("PNG"), std::string::npos) << what;

  const fs::path good = dir / "good.png";
  write_png(good.string(), codes_with_alpha(64, 64));
  const std::string bytes = slurp(good);
  const fs::path truncated = dir / "truncated.png";
  spit(truncated, bytes.substr(0, bytes.size() / 2));
  what = error_of([&] { read_image(truncated.string()); });
  EXPECT_NE(what.find("truncated.png"), std::string::npos) << what;

  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5a; // CRC / zlib error inside the IDAT data
  spit(dir / "flipped.png", flipped);
  EXPECT_THROW(read_image((dir / "flipped.png").string()), InputError);
}

TEST(ImageIo, CorruptExrIsClearError) {
  const auto dir = test::temp_dir("corrupt");
  spit(dir / "garbage.exr", "not an exr");
  const std::string what = error_of([&] { read_image((dir / "garbage.exr").string()); });
  EXPECT_NE(what.find("garbage.exr"), std::string::npos) << what;
  EXPECT_NE(what.find("EXR"), std::string::npos) << what;

  write_exr((dir / "good.exr").string(), codes_with_alpha(40, 40));
  const std::string bytes = slurp(dir / "good.exr");
  spit(dir / "truncated.exr", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(read_image((dir / "truncated.exr").string()), InputError);
}

TEST(ImageIo, RejectsUnknownExtensionAndMissingFile) {
  const auto dir = test::temp_dir("ext");
  EXPECT_NE(error_of([&] { write_image((dir / "x.jpg").string(), Image(2, 2)); }).find("expected .png or .exr"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_image((dir / "x.tga").string()); }).find("unknown image extension"), std::string::npos);
  EXPECT_NE(error_of([&] { read_image((dir / "none.png").string()); }).find("does not exist"), std::string::npos);
  EXPECT_THROW(write_png((dir / "empty.png").string(), Image()), InputError);
}

} // namespace
} // namespace focal
