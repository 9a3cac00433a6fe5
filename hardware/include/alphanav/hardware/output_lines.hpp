// The seam between the TB6612 logic and libgpiod: a set of output lines
// requested together. The real one is libgpiod's; tests use a recorder.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace alphanav::hardware {

class OutputLines {
 public:
  virtual ~OutputLines() = default;
  /// One level (0/1) per requested line, in request order.
  virtual void set_values(const std::vector<int>& values) = 0;
};

/// Opens `offsets` on `chip` as outputs, all low. Throws HardwareError.
using OutputLinesFactory =
    std::function<std::unique_ptr<OutputLines>(const std::string& chip, const std::vector<unsigned>& offsets)>;

/// libgpiod 1.6 (`gpiod.hpp`): requests the lines as outputs for consumer
/// "alphanav"; errors name the chip/line and the likely fix.
std::unique_ptr<OutputLines> open_gpiod_lines(const std::string& chip, const std::vector<unsigned>& offsets);

}  // namespace alphanav::hardware
