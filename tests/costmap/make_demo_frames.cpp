// Writes params/worlds/room.pgm/.yaml and the rendered depth frames in
// params/worlds/room_frames/ (run by hand when the world changes; the output
// is committed, and test_demo_frames checks it is still what this renders).
#include <cstdio>
#include <string>

#include "../sim_world/synthetic_depth.hpp"
#include "alphanav/map_io/map_io.hpp"

using namespace alphanav;

namespace {
// The room: 4 m x 4 m, walls 0.1 m thick and 0.5 m high, one box that moves.
std::vector<testing::Box> walls() {
  return {{{-2.0, -2.0, 0}, {2.0, -1.9, 0.5}},
          {{-2.0, 1.9, 0}, {2.0, 2.0, 0.5}},
          {{-2.0, -2.0, 0}, {-1.9, 2.0, 0.5}},
          {{1.9, -2.0, 0}, {2.0, 2.0, 0.5}}};
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "params/worlds";
  // The static map: walls only (the box is what the camera discovers).
  map_io::GreyImage img{80, 80, std::vector<std::uint8_t>(6400, 254)};
  for (int row = 0; row < 80; ++row)
    for (int col = 0; col < 80; ++col)
      if (row < 2 || row >= 78 || col < 2 || col >= 78) img.pixels[static_cast<std::size_t>(row * 80 + col)] = 0;
  map_io::write_pgm(dir + "/room.pgm", img);
  std::FILE* y = std::fopen((dir + "/room.yaml").c_str(), "w");
  std::fputs(
      "image: room.pgm\nresolution: 0.05\norigin: [-2.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: "
      "0.196\n",
      y);
  std::fclose(y);
  const auto k = testing::d435();
  const auto cam = testing::camera_pose(-1.5, 0.0, 0.0);  // robot at (-1.5, 0) facing +x
  const testing::Box positions[] = {{{0.0, -0.15, 0}, {0.3, 0.15, 0.2}}, {{0.3, 0.4, 0}, {0.6, 0.7, 0.2}}};
  int n = 0;
  for (const auto& box : positions) {
    auto scene = walls();
    scene.push_back(box);
    const auto mm = testing::render(k, cam, scene);
    map_io::Depth16Image out{k.width, k.height, mm};
    char name[64];
    std::snprintf(name, sizeof name, "/room_frames/frame_%03d.png", n++);
    map_io::write_png16(dir + name, out);
  }
  std::printf("wrote %s/room.{pgm,yaml} and %d frames\n", dir.c_str(), n);
  return 0;
}
