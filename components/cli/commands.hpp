// The alphanav subcommands. Each returns the process exit code.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "alphanav/runtime/launch.hpp"

namespace alphanav::cli {

using Args = std::vector<std::string>;

int run_command(const Args& args);  // alphanav run LAUNCH.yaml ...
/// Runs `launch`'s components until shutdown (what `run` does once its
/// options are read; `record` and `play` run a launch of their own).
int run_launch(const runtime::LaunchDescription& launch, const std::vector<runtime::ParamsFileEntry>& extra,
               std::optional<double> time_scale, const std::optional<std::string>& ros_distro);
int record_command(const Args& args);      // alphanav record -o DIR ...
int bag_command(const Args& args);         // alphanav bag info BAG
int play_command(const Args& args);        // alphanav play BAG ...
int components_command(const Args& args);  // alphanav components
int plan_command(const Args& args);        // alphanav plan --map M --start X,Y --goal X,Y
int bench_movingai(const Args& args);      // alphanav bench movingai ...
int bench_replan(const Args& args);        // alphanav bench replan ...
int bench_paper(const Args& args);         // alphanav bench paper
int bench_costmap(const Args& args);       // alphanav bench costmap
int bench_service(const Args& args);       // alphanav bench service
int bench_filters(const Args& args);       // alphanav bench filters
int bench_flood(const Args& args);         // alphanav bench flood
int motor_command(const Args& args);       // alphanav motor calibrate ...

}  // namespace alphanav::cli
