// The TB6612 logic through the OutputLines seam (no GPIO chip here).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include <unistd.h>

#include "../support/wait_until.hpp"
#include "alphanav/hardware/tb6612.hpp"

using namespace alphanav::hardware;
using namespace std::chrono_literals;
using alphanav::test::wait_until;

namespace {
struct FakeLines : OutputLines {
  std::mutex* m;
  std::vector<std::vector<int>>* history;
  void set_values(const std::vector<int>& v) override {
    std::lock_guard<std::mutex> lock(*m);
    history->push_back(v);
  }
};
struct Recorder {
  std::mutex m;
  std::vector<std::vector<int>> history;
  std::string chip;
  std::vector<unsigned> offsets;
  OutputLinesFactory factory() {
    return [this](const std::string& c, const std::vector<unsigned>& o) {
      chip = c;
      offsets = o;
      auto l = std::make_unique<FakeLines>();
      l->m = &m;
      l->history = &history;
      return l;
    };
  }
  // Direction pins seen while a PWM pin was high (AIN1, AIN2, BIN1, BIN2), and whether each PWM was ever on.
  void summary(std::vector<int>& dir, bool& a_on, bool& b_on) {
    std::lock_guard<std::mutex> lock(m);
    a_on = b_on = false;
    for (const auto& v : history) {
      if (v[2] || v[5]) dir = {v[0], v[1], v[3], v[4]};
      a_on = a_on || v[2];
      b_on = b_on || v[5];
    }
  }
  std::vector<int> last() {
    std::lock_guard<std::mutex> lock(m);
    return history.back();
  }
  void clear() {
    std::lock_guard<std::mutex> lock(m);
    history.clear();
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(m);
    return history.size();
  }
  // Forgets what was written before (call right after Tb6612Driver::set, which
  // takes the driver's lock: every later write uses the new duties), then waits
  // until the PWM thread wrote `writes` times (a few PWM cycles).
  bool fresh_cycles(std::size_t writes = 6) {
    clear();
    return wait_until([&] { return size() >= writes; }, 10s);
  }
};
}  // namespace

TEST_CASE("TB6612 requests the AlphaBot2 lines and drives Waveshare's levels for each sign") {
  Recorder rec;
  {
    Tb6612Driver d({}, rec.factory());
    CHECK(rec.chip == "gpiochip0");
    CHECK(rec.offsets == std::vector<unsigned>{12, 13, 6, 20, 21, 26});  // AIN1 AIN2 PWMA BIN1 BIN2 PWMB
    d.set(0.5, 0.5);
    REQUIRE(rec.fresh_cycles());
    std::vector<int> dir;
    bool a_on, b_on;
    rec.summary(dir, a_on, b_on);
    CHECK(a_on);
    CHECK(b_on);
    CHECK(dir == std::vector<int>{0, 1, 0, 1});  // forward: IN1 = 0, IN2 = 1 (Waveshare forward())
    d.set(-0.5, 0.7);
    REQUIRE(rec.fresh_cycles());
    rec.summary(dir, a_on, b_on);
    CHECK(dir == std::vector<int>{1, 0, 0, 1});  // left (A) backward, right (B) forward
    d.stop();
    CHECK(rec.last() == std::vector<int>(6, 0));
    d.set(1.0, 0.0);
    REQUIRE(rec.fresh_cycles(2));  // destroyed while the PWM thread runs
  }
  CHECK(rec.last() == std::vector<int>(6, 0));  // destroyed: everything low
}

TEST_CASE("TB6612 channel mapping, inversion and bad duties") {
  Recorder rec;
  Tb6612Config c;
  c.left_is_channel_a = false;
  c.invert_right = true;
  Tb6612Driver d(c, rec.factory());
  d.set(0.5, 0.5);  // right on A, inverted → A backward; left on B forward
  REQUIRE(rec.fresh_cycles());
  std::vector<int> dir;
  bool a_on, b_on;
  rec.summary(dir, a_on, b_on);
  CHECK(dir == std::vector<int>{1, 0, 0, 1});
  d.set(std::nan(""), 7.0);  // NaN → 0 (A off), 7 → full (B on)
  REQUIRE(rec.fresh_cycles());
  rec.summary(dir, a_on, b_on);
  CHECK_FALSE(b_on);  // B is the left wheel: NaN → off
  CHECK(a_on);        // A is the right wheel: full
  CHECK_THROWS_AS(
      Tb6612Driver(Tb6612Config{"gpiochip0", 12, 13, 6, 20, 21, 26, true, false, false, 1.0}, rec.factory()),
      HardwareError);
}

TEST_CASE("without a GPIO chip the libgpiod backend fails with a clear error") {
  try {
    open_gpiod_lines("gpiochip_does_not_exist", {12});
    FAIL("opened a chip that does not exist");
  } catch (const HardwareError& e) {
    CHECK_THAT(e.what(), Catch::Contains("gpiochip_does_not_exist") && Catch::Contains("--device"));
  }
}

namespace {
std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  return s;
}
}  // namespace

TEST_CASE("TB6612 with hardware PWM writes sysfs duty cycles and keeps direction on GPIO") {
  const auto root = std::filesystem::temp_directory_path() / ("alphanav_pwm_" + std::to_string(::getpid()));
  for (const char* ch : {"pwm0", "pwm1"}) {
    std::filesystem::create_directories(root / "pwmchip0" / ch);
    for (const char* f : {"period", "duty_cycle", "enable"}) std::ofstream(root / "pwmchip0" / ch / f) << "";
  }
  for (const char* f : {"export", "unexport"}) std::ofstream(root / "pwmchip0" / f) << "";
  Recorder rec;
  {
    Tb6612Config c;
    c.hw_pwm_chip = 0;
    c.sysfs_pwm_root = root.string();
    Tb6612Driver d(c, rec.factory());
    CHECK(read_file(root / "pwmchip0/pwm0/period") == "2000000");  // 500 Hz
    CHECK(read_file(root / "pwmchip0/pwm0/enable") == "1");
    d.set(0.5, -0.25);
    CHECK(read_file(root / "pwmchip0/pwm0/duty_cycle") == "1000000");
    CHECK(read_file(root / "pwmchip0/pwm1/duty_cycle") == "500000");
    CHECK(rec.last() == std::vector<int>{0, 1, 0, 1, 0, 0});  // A forward, B backward, GPIO PWM lines low
    d.stop();
    CHECK(read_file(root / "pwmchip0/pwm0/duty_cycle") == "0");
    CHECK(rec.last() == std::vector<int>(6, 0));
    d.set(1.0, 1.0);
  }
  CHECK(read_file(root / "pwmchip0/pwm0/duty_cycle") == "0");
  CHECK(read_file(root / "pwmchip0/pwm0/enable") == "0");
  CHECK_THROWS_WITH(SysfsPwmChannel(7, 0, 500.0, root.string()),
                    Catch::Contains("pwmchip7") && Catch::Contains("overlay"));
  std::filesystem::remove_all(root);
}
