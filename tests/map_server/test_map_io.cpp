// nav2_map_server's loading rules on hand-made PGMs.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "alphanav/map_io/map_io.hpp"

namespace io = alphanav::map_io;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("alphanav_map_io_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

// A 4x2 image: top row 0, 100, 128, 255; bottom row 250, 200, 60, 10.
std::string pgm() {
  std::string s = "P5\n# hand-made\n4 2\n255\n";
  for (int v : {0, 100, 128, 255, 250, 200, 60, 10}) s.push_back(static_cast<char>(v));
  return s;
}

std::string yaml(const std::string& extra, const std::string& mode = "") {
  return "image: m.pgm\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" +
         extra + (mode.empty() ? "" : "mode: " + mode + "\n");
}
}  // namespace

TEST_CASE("trinary maps threshold occupancy, and row 0 of the image is the top") {
  TempDir d;
  d.write("m.pgm", pgm());
  const auto m = io::load_occupancy_map(d.write("m.yaml", yaml("negate: 0\n")));
  REQUIRE(m.width == 4);
  REQUIRE(m.height == 2);
  CHECK(m.meta.origin[0] == -1.0);
  // occ = (255 - p) / 255: 0 → 1.0 (100), 100 → 0.61 (unknown), 128 → 0.50 (unknown), 255 → 0 (free)
  const std::vector<std::int8_t> top = {100, -1, -1, 0};
  // 250 → 0.02 free, 200 → 0.216 unknown, 60 → 0.76 occupied, 10 → 0.96 occupied
  const std::vector<std::int8_t> bottom = {0, -1, 100, 100};
  for (int x = 0; x < 4; ++x) {
    CHECK(m.data[static_cast<std::size_t>(4 + x)] == top[static_cast<std::size_t>(x)]);  // my = 1 is the top row
    CHECK(m.data[static_cast<std::size_t>(x)] == bottom[static_cast<std::size_t>(x)]);
  }
  const auto c = io::to_costmap(m);
  CHECK(c.at({0, 1}) == 254);
  CHECK(c.at({1, 1}) == 255);
  CHECK(c.at({3, 1}) == 0);
}

TEST_CASE("negate flips the occupancy of a pixel") {
  TempDir d;
  d.write("m.pgm", pgm());
  const auto m = io::load_occupancy_map(d.write("m.yaml", yaml("negate: 1\n")));
  CHECK(m.data[4] == 0);    // pixel 0: occ = 0
  CHECK(m.data[7] == 100);  // pixel 255: occ = 1
}

TEST_CASE("scale mode gives graded values between the thresholds, raw the pixel itself") {
  TempDir d;
  d.write("m.pgm", pgm());
  const auto s = io::load_occupancy_map(d.write("s.yaml", yaml("negate: 0\n", "scale")));
  // pixel 128: occ = 0.498 → 1 + 98 * (0.498 - 0.196) / (0.65 - 0.196)
  CHECK(s.data[6] == static_cast<std::int8_t>(1 + 98 * ((127.0 / 255.0) - 0.196) / (0.65 - 0.196)));
  CHECK(s.data[4] == 100);
  CHECK(s.data[7] == 0);
  const auto r = io::load_occupancy_map(d.write("r.yaml", yaml("negate: 0\n", "raw")));
  CHECK(r.data[5] == 100);
  CHECK(r.data[0] == static_cast<std::int8_t>(250));
}

TEST_CASE("bad map files are errors naming the file and key") {
  TempDir d;
  d.write("m.pgm", pgm());
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("a.yaml", "resolution: 0.1\n")), Catch::Contains("'image'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("b.yaml", yaml("negate: 0\n").replace(0, 12, "image: no.pgm"))),
                    Catch::Contains("no.pgm") && Catch::Contains("'image'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("c.yaml",
                                                   "image: m.pgm\nresolution: -1\norigin: [0,0,0]\nnegate: 0\n"
                                                   "occupied_thresh: 0.6\nfree_thresh: 0.2\n")),
                    Catch::Contains("'resolution'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("d.yaml",
                                                   "image: m.pgm\nresolution: 0.1\norigin: [0,0]\nnegate: 0\n"
                                                   "occupied_thresh: 0.6\nfree_thresh: 0.2\n")),
                    Catch::Contains("'origin'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("e.yaml",
                                                   "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\n"
                                                   "occupied_thresh: 0.2\nfree_thresh: 0.6\n")),
                    Catch::Contains("'free_thresh'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("f.yaml",
                                                   "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\n"
                                                   "occupied_thresh: 1.5\nfree_thresh: 0.2\n")),
                    Catch::Contains("'occupied_thresh'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("g.yaml", yaml("negate: 0\n", "fancy"))), Catch::Contains("'mode'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("h.yaml", yaml("negate: 0\nnegat: 1\n"))),
                    Catch::Contains("'negat'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("i.yaml", yaml("negate: maybe\n"))), Catch::Contains("'negate'"));
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("j.yaml", "image: [m.pgm\n")), Catch::Contains("j.yaml"));
  d.write("t.pgm", "P5\n4 2\n255\nab");
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("k.yaml", yaml("negate: 0\n").replace(0, 12, "image: t.pgm"))),
                    Catch::Contains("truncated"));
  d.write("p.pgm", "P6\n4 2\n255\n");
  CHECK_THROWS_WITH(io::load_occupancy_map(d.write("l.yaml", yaml("negate: 0\n").replace(0, 12, "image: p.pgm"))),
                    Catch::Contains("P5"));
}

TEST_CASE("Moving AI maps accept LF and CRLF and reject ragged rows") {
  TempDir d;
  const auto lf = io::load_movingai_map(d.write("a.map", "type octile\nheight 2\nwidth 3\nmap\n.@.\nT..\n"));
  CHECK(lf.at({1, 0}) == 254);
  CHECK(lf.at({0, 1}) == 254);
  CHECK(lf.at({2, 1}) == 0);
  const auto crlf =
      io::load_movingai_map(d.write("b.map", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\nT..\r\n"));
  CHECK(crlf.cells == lf.cells);
  CHECK_THROWS_WITH(io::load_movingai_map(d.write("c.map", "type octile\nheight 2\nwidth 3\nmap\n.@\nT..\n")),
                    Catch::Contains("c.map:5"));
}
