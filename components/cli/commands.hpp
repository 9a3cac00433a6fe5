// The alphanav subcommands. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace alphanav::cli {

using Args = std::vector<std::string>;

int run_command(const Args& args);         // alphanav run LAUNCH.yaml ...
int components_command(const Args& args);  // alphanav components
int plan_command(const Args& args);        // alphanav plan --map M --start X,Y --goal X,Y
int bench_movingai(const Args& args);      // alphanav bench movingai ...
int bench_replan(const Args& args);        // alphanav bench replan ...
int bench_paper(const Args& args);         // alphanav bench paper
int bench_costmap(const Args& args);       // alphanav bench costmap
int bench_service(const Args& args);       // alphanav bench service
int motor_command(const Args& args);       // alphanav motor calibrate ...

}  // namespace alphanav::cli
