# What touches the world: the TB6612 motor driver on libgpiod (v1.6 C++ API)
# and the simulated/trace twins. Compiled and unit-tested everywhere through
# the OutputLines seam; only open_gpiod_lines needs a real GPIO chip.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GPIODCXX REQUIRED IMPORTED_TARGET libgpiodcxx)
add_library(alphanav_hardware STATIC src/tb6612.cpp src/gpiod_lines.cpp src/ir_sensors.cpp src/sysfs_pwm.cpp)
target_include_directories(alphanav_hardware PUBLIC include)
target_link_libraries(alphanav_hardware PUBLIC Threads::Threads PRIVATE PkgConfig::GPIODCXX alphanav_warnings)
add_subdirectory(sim_world)
