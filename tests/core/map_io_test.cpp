#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/map_io.hpp"
#include "support/scratch_dir.hpp"

namespace cganrrt::core {
namespace {
namespace fs = std::filesystem;

class MapIo : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.path(name); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  std::string error_of(const std::string& file) const {
    try {
      load_map(path(file));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  testing::ScratchDir scratch_{"cganrrt_map_io"};
};

TEST_F(MapIo, ImageDarkPixelsAreObstaclesColouredMarksAreFree) {
  RgbImage image(5, 3);
  image.set(1, 1, {0, 0, 0});
  image.set(2, 1, {100, 100, 100});
  image.set(3, 1, {255, 0, 0});  // a red start disc stays free
  image.set(4, 1, {0, 0, 255});
  save_png(path("m.png"), image);
  const OccupancyGrid map = load_map(path("m.png"));
  EXPECT_EQ(map.width(), 5);
  EXPECT_EQ(map.height(), 3);
  EXPECT_TRUE(map.occupied(1, 1));
  EXPECT_TRUE(map.occupied(2, 1));
  EXPECT_FALSE(map.occupied(3, 1));
  EXPECT_FALSE(map.occupied(4, 1));
  EXPECT_FALSE(map.occupied(0, 0));
}

TEST_F(MapIo, RosMapHonoursNegateAndThresholds) {
  RgbImage image(4, 1);
  image.set(0, 0, {0, 0, 0});        // p = 1: occupied
  image.set(1, 0, {254, 254, 254});  // p ~ 0: free
  image.set(2, 0, {205, 205, 205});  // p = 0.196: unknown -> obstacle
  image.set(3, 0, {230, 230, 230});  // p = 0.098: free
  save_png(path("ros.png"), image);
  write("map.yaml",
        "image: ros.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  OccupancyGrid map = load_map(path("map.yaml"));
  EXPECT_TRUE(map.occupied(0, 0));
  EXPECT_FALSE(map.occupied(1, 0));
  EXPECT_TRUE(map.occupied(2, 0));
  EXPECT_FALSE(map.occupied(3, 0));
  write("neg.yaml",
        "image: ros.png\nresolution: 1\nnegate: 1\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\n");
  map = load_map(path("neg.yaml"));
  EXPECT_FALSE(map.occupied(0, 0));
  EXPECT_TRUE(map.occupied(1, 0));
}

TEST_F(MapIo, RosMapErrors) {
  write("noimage.yaml", "resolution: 1\n");
  EXPECT_NE(error_of("noimage.yaml").find("image: missing"), std::string::npos);
  write("missing.yaml", "image: nothere.pgm\nresolution: 1\n");
  EXPECT_NE(error_of("missing.yaml").find("nothere.pgm: no such file"), std::string::npos);
  write("thresh.yaml", "image: x.png\noccupied_thresh: 0.1\nfree_thresh: 0.5\n");
  EXPECT_NE(error_of("thresh.yaml").find("free_thresh <= occupied_thresh"), std::string::npos);
  write("mode.yaml", "image: x.png\nmode: raw\n");
  EXPECT_NE(error_of("mode.yaml").find("mode: 'raw' is not supported"), std::string::npos);
  // Checked as map_server checks them.
  const std::pair<const char*, const char*> cases[] = {
      {"image: x.png\nresolution: 0\n", "resolution: expected a finite number > 0"},
      {"image: x.png\nresolution: -0.05\n", "resolution: expected a finite number > 0"},
      {"image: x.png\nresolution: .nan\n", "resolution: expected a finite number > 0"},
      {"image: x.png\norigin: [1, 2]\n", "origin: expected [x, y, yaw], exactly three"},
      {"image: x.png\norigin: [1, 2, 3, 4]\n", "origin: expected [x, y, yaw], exactly three"},
      {"image: x.png\norigin: [1, a, 0]\n", "origin: expected [x, y, yaw], exactly three"},
      {"image: x.png\nresolutoin: 0.05\n", "resolutoin: unknown key (did you mean 'resolution'?)"},
      {"image: x.png\noccupied_thresh: 1.5\n", "free_thresh <= occupied_thresh <= 1"},
      {"image: x.png\nmode: binary\n", "mode: 'binary' is not a map_server mode"},
  };
  for (const auto& [text, message] : cases) {
    write("bad.yaml", text);
    EXPECT_NE(error_of("bad.yaml").find(message), std::string::npos)
        << text << " -> " << error_of("bad.yaml");
  }
}

TEST_F(MapIo, WorldFrameFollowsMapServer) {
  // Yaw 0: the lower-left corner is the origin, y points up.
  WorldFrame f;
  f.resolution = 0.05;
  f.origin_x = -2.0;
  f.origin_y = 1.0;
  f.height_px = 100;
  const Point2 corner = f.to_world({0, 100});
  EXPECT_DOUBLE_EQ(corner.x, -2.0);
  EXPECT_DOUBLE_EQ(corner.y, 1.0);
  const Point2 p = f.to_world({10, 80});  // 10 px right, 20 px up
  EXPECT_NEAR(p.x, -2.0 + 0.5, 1e-12);
  EXPECT_NEAR(p.y, 1.0 + 1.0, 1e-12);
  // Yaw 90 degrees: the image's x axis points along the map's y axis.
  f.yaw = std::acos(-1.0) / 2;
  const Point2 q = f.to_world({10, 100});
  EXPECT_NEAR(q.x, -2.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0 + 0.5, 1e-12);
  // Round trips, any yaw.
  for (const double yaw : {0.0, 0.3, -2.5}) {
    f.yaw = yaw;
    for (const Point2 px : {Point2{0, 0}, Point2{12.5, 77.25}, Point2{99.9, 0.1}}) {
      const Point2 back = f.to_pixel(f.to_world(px));
      EXPECT_NEAR(back.x, px.x, 1e-9);
      EXPECT_NEAR(back.y, px.y, 1e-9);
    }
  }
  // From the YAML; refused for other formats.
  write("frame.yaml", "image: x.png\nresolution: 0.1\norigin: [3, 4, 0.5]\n");
  const WorldFrame g = load_world_frame(path("frame.yaml"), 64);
  EXPECT_DOUBLE_EQ(g.resolution, 0.1);
  EXPECT_DOUBLE_EQ(g.origin_x, 3);
  EXPECT_DOUBLE_EQ(g.origin_y, 4);
  EXPECT_DOUBLE_EQ(g.yaw, 0.5);
  EXPECT_EQ(g.height_px, 64);
  try {
    load_world_frame(path("x.png"), 64);
    FAIL() << "a PNG has no world frame";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a ROS map_server YAML"), std::string::npos);
  }
  write("noorigin.yaml", "image: x.png\nresolution: 0.1\n");
  try {
    load_world_frame(path("noorigin.yaml"), 64);
    FAIL() << "no origin";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no origin"), std::string::npos);
  }
}

TEST_F(MapIo, MovingAiLfAndCrlf) {
  const std::string lf = "type octile\nheight 2\nwidth 4\nmap\n.@G.\nTSW.\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  for (const std::string& text : {lf, crlf}) {
    write("m.map", text);
    const OccupancyGrid map = load_map(path("m.map"));
    ASSERT_EQ(map.width(), 4);
    ASSERT_EQ(map.height(), 2);
    EXPECT_FALSE(map.occupied(0, 0));
    EXPECT_TRUE(map.occupied(1, 0));
    EXPECT_FALSE(map.occupied(2, 0));
    EXPECT_TRUE(map.occupied(0, 1));
    EXPECT_FALSE(map.occupied(1, 1));
    EXPECT_TRUE(map.occupied(2, 1));
  }
}

TEST_F(MapIo, MovingAiErrorsNameTheLine) {
  write("short.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n");
  EXPECT_NE(error_of("short.map").find("expected 3 map rows, found 2"), std::string::npos);
  write("char.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n");
  EXPECT_NE(error_of("char.map").find("line 5: column 2: unknown terrain character 'x'"),
            std::string::npos)
      << error_of("char.map");
  write("type.map", "type hex\nheight 1\nwidth 1\nmap\n.\n");
  EXPECT_NE(error_of("type.map").find("type 'hex' is not supported"), std::string::npos);
  write("huge.map", "type octile\nheight 50000\nwidth 50000\nmap\n");
  EXPECT_NE(error_of("huge.map").find("between 1 and 8192"), std::string::npos);
}

TEST_F(MapIo, BrokenImagesAreClearErrors) {
  write("empty.png", "");
  EXPECT_NE(error_of("empty.png").find("empty"), std::string::npos);
  write("text.png", "this is not an image");
  EXPECT_NE(error_of("text.png").find("not a readable image"), std::string::npos);
  EXPECT_NE(error_of("absent.png").find("no such file"), std::string::npos);
  // A PNG header announcing 50000 x 50000 pixels is refused before decoding.
  std::string huge = "\x89PNG\r\n\x1a\n";
  huge += std::string("\0\0\0\rIHDR", 8);
  huge += std::string("\x00\x00\xc3\x50\x00\x00\xc3\x50", 8);
  huge += std::string(20, '\0');
  write("huge.png", huge);
  EXPECT_NE(error_of("huge.png").find("larger than the limit"), std::string::npos);
  // So are huge Netpbm, BMP and JPEG headers (found by fuzzing: the decoder tried to allocate).
  write("huge.pgm", "P5\n# comment\n362222 2222\n255\n");
  EXPECT_NE(error_of("huge.pgm").find("362222x2222 pixels is larger"), std::string::npos);
  std::string bmp = "BM" + std::string(12, '\0') + std::string("\x28\0\0\0", 4) +
                    std::string("\x50\xc3\0\0\x50\xc3\0\0", 8) + std::string(30, '\0');
  write("huge.bmp", bmp);
  EXPECT_NE(error_of("huge.bmp").find("50000x50000 pixels"), std::string::npos);
  const std::string jpeg =
      std::string("\xff\xd8\xff\xc0\x00\x11\x08\xc3\x50\xc3\x50", 11) + std::string(20, '\0');
  write("huge.jpg", jpeg);
  EXPECT_NE(error_of("huge.jpg").find("50000x50000 pixels"), std::string::npos);
  // Formats that are not map images are refused rather than handed to a decoder.
  write("anim.gif", "GIF89a\x10\x00\x10\x00");
  EXPECT_NE(error_of("anim.gif").find("expected PNG, JPEG, BMP or PGM"), std::string::npos);
}

TEST_F(MapIo, WritesThroughSymbolicLinksAndRefusesToReplaceOutputsOrInputs) {
  write_file_atomic(path("target.txt"), "old");
  fs::create_symlink("target.txt", path("link.txt"));
  fs::create_symlink("link.txt", path("link2.txt"));
  write_file_atomic(path("link2.txt"), "new");
  EXPECT_TRUE(fs::is_symlink(path("link2.txt")));
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(read_file(path("target.txt")), "new");
  // A dangling link's target is created.
  fs::create_symlink("later.txt", path("dangling.txt"));
  write_file_atomic(path("dangling.txt"), "made");
  EXPECT_EQ(read_file(path("later.txt")), "made");
  EXPECT_TRUE(fs::is_symlink(path("dangling.txt")));

  const auto error_of = [](const std::vector<NamedPath>& in, const std::vector<NamedPath>& out) {
    try {
      check_distinct_paths(in, out);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string map = path("m.png");
  EXPECT_NE(error_of({{"--map", map}}, {{"--image", path("link.txt")}, {"--json", map}})
                .find("--json " + map + ": is the --map file"),
            std::string::npos);
  EXPECT_NE(error_of({}, {{"--json", path("target.txt")}, {"--image", path("./link2.txt")}})
                .find("is also the --json file"),
            std::string::npos);
  EXPECT_EQ(error_of({{"--map", map}, {"--config", ""}},
                     {{"--json", "-"}, {"--image", path("a.png")}, {"--heatmap", ""}}),
            "no error");
}

TEST_F(MapIo, AtomicWriteLeavesNoTemporaryFiles) {
  write_file_atomic(path("a.txt"), "hello");
  EXPECT_EQ(read_file(path("a.txt")), "hello");
  write_file_atomic(path("a.txt"), "bye");
  EXPECT_EQ(read_file(path("a.txt")), "bye");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(scratch_.root())) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_file_atomic(path("no/such/dir/a.txt"), "x"), InputError);
}

}  // namespace
}  // namespace cganrrt::core
