// The alphanav subcommands. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace alphanav::cli {

using Args = std::vector<std::string>;

int run_command(const Args& args);         // alphanav run LAUNCH.yaml ...
int components_command(const Args& args);  // alphanav components

}  // namespace alphanav::cli
