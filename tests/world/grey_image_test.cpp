// Expected grey values were obtained once with PIL 9.4 (Debian 12's python3-pil):
// Image.open(f).convert("L") on the same bytes, which is how verify_traj.py reads maps.
#include "world/grey_image.hpp"

#include <gtest/gtest.h>

#include "util/input_error.hpp"
#include "world/world_test_support.hpp"

namespace bowc {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr std::size_t kMax = 1 << 24;

Bytes grey(const Bytes& file) { return decode_grey_image(file, "t.png", "map.image", kMax).pixels; }

Bytes be16(std::initializer_list<unsigned> v) {
  Bytes b;
  for (unsigned x : v) { b.push_back(static_cast<std::uint8_t>(x >> 8)); b.push_back(static_cast<std::uint8_t>(x)); }
  return b;
}

TEST(MapImagePng, EightBitGreyIsTakenAsIs) {
  EXPECT_EQ(grey(test::png_bytes(3, 1, 8, 0, {{0, 128, 255}})), (Bytes{0, 128, 255}));
}

TEST(MapImagePng, SubByteGreyIsScaled) {
  EXPECT_EQ(grey(test::png_bytes(4, 1, 2, 0, {{0b00011011}})), (Bytes{0, 85, 170, 255}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 4, 0, {{0x7f}})), (Bytes{119, 255}));
  EXPECT_EQ(grey(test::png_bytes(8, 1, 1, 0, {{0b10100000}})), (Bytes{255, 0, 255, 0, 0, 0, 0, 0}));
}

TEST(MapImagePng, SixteenBitGreyIsClippedLikePil) {
  EXPECT_EQ(grey(test::png_bytes(3, 1, 16, 0, {be16({0x00ff, 0x0100, 0x1234})})), (Bytes{255, 255, 255}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 16, 0, {be16({0, 88})})), (Bytes{0, 88}));
}

TEST(MapImagePng, ColourUsesPilLuma) {
  EXPECT_EQ(grey(test::png_bytes(4, 1, 8, 2, {{255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 200, 30}})),
            (Bytes{76, 150, 29, 124}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 16, 2, {be16({0x1234, 0x5678, 0x9abc, 0xffff, 0, 0x00ff})})),
            (Bytes{73, 76}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 8, 6, {{255, 0, 0, 0, 0, 255, 0, 10}})), (Bytes{76, 150}));
  EXPECT_EQ(grey(test::png_bytes(1, 1, 16, 6, {be16({0x1234, 0x5678, 0x9abc, 0})})), (Bytes{73}));
}

TEST(MapImagePng, AlphaAndPalettes) {
  EXPECT_EQ(grey(test::png_bytes(2, 1, 8, 4, {{100, 0, 200, 255}})), (Bytes{100, 200}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 16, 4, {be16({0x1234, 0, 0xff00, 0xffff})})), (Bytes{18, 255}));
  EXPECT_EQ(grey(test::png_bytes(4, 1, 2, 3, {{0b00011011}}, {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 200, 30})),
            (Bytes{76, 150, 29, 124}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 8, 3, {{0, 1}}, {255, 0, 0, 0, 255, 0}, {0})), (Bytes{76, 150}));
  EXPECT_EQ(grey(test::png_bytes(2, 1, 8, 0, {{100, 200}}, {}, {0, 100})), (Bytes{100, 200}));
}

TEST(MapImagePng, RowsStayTopFirst) {
  const auto img = decode_grey_image(test::png_bytes(2, 2, 8, 0, {{1, 2}, {3, 4}}), "t.png", "f", kMax);
  EXPECT_EQ(img.width, 2);
  EXPECT_EQ(img.height, 2);
  EXPECT_EQ(img.pixels, (Bytes{1, 2, 3, 4}));
}

TEST(MapImagePng, BrokenFilesAreInputErrors) {
  Bytes png = test::png_bytes(8, 8, 8, 0, std::vector<Bytes>(8, Bytes(8, 7)));
  png.resize(png.size() - 30);
  try {
    grey(png);
    FAIL() << "truncated PNG accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "map.image");
    EXPECT_NE(std::string(e.what()).find("not a readable PNG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(grey(Bytes{'G', 'I', 'F', '8', '9', 'a'}), InputError);
  EXPECT_THROW(decode_grey_image(test::png_bytes(100, 100, 8, 0, std::vector<Bytes>(100, Bytes(100, 0))), "big.png",
                                 "map.image", 5000),
               InputError);
}

Bytes pgm(const std::string& text) { return Bytes(text.begin(), text.end()); }

TEST(MapImagePgm, BinaryAsciiCommentsAndMaxval) {
  Bytes p5 = pgm("P5 # c\n# comment\n3 # x\n 1\n255\n");
  p5.insert(p5.end(), {1, 2, 3});
  EXPECT_EQ(grey(p5), (Bytes{1, 2, 3}));
  EXPECT_EQ(grey(pgm("P2\n3 1\n15\n0 7 15\n")), (Bytes{0, 119, 255}));
  EXPECT_EQ(grey(pgm("P2\n8 1\n100\n0 1 2 3 4 5 6 7\n")), (Bytes{0, 3, 5, 8, 10, 13, 15, 18}));
  EXPECT_EQ(grey(pgm("P2\n3 1\n1000\n0 300 1000")), (Bytes{0, 255, 255}));
  Bytes wide = pgm("P5\n3 1\n1000\n");
  wide.insert(wide.end(), {0, 0, 0, 3, 3, 232});  // 0, 3, 1000 -> 0, 197, 65535 -> clipped
  EXPECT_EQ(grey(wide), (Bytes{0, 197, 255}));
  Bytes full = pgm("P5\n3 1\n65535\n");
  full.insert(full.end(), {0, 0, 0, 3, 3, 232});
  EXPECT_EQ(grey(full), (Bytes{0, 3, 255}));
}

TEST(MapImagePgm, MalformedPgmIsAnInputError) {
  EXPECT_THROW(grey(pgm("P5\n3 1\n255\n\x01")), InputError);  // too few pixels
  EXPECT_THROW(grey(pgm("P2\n2 1\n15\n3 16\n")), InputError);  // above maxval
  EXPECT_THROW(grey(pgm("P2\nx 1\n15\n")), InputError);
  EXPECT_THROW(grey(pgm("P5\n2 1\n0\n")), InputError);
}

}  // namespace
}  // namespace bowc
