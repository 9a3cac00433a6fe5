// The built-in page (page/index.html), compiled into the binary so that it
// is there wherever the binary is: no install step, nothing fetched.
#pragma once

#include <string_view>

namespace alphanav::components::foxglove_server {

std::string_view page_html();

}  // namespace alphanav::components::foxglove_server
