# Fuzz targets: each takes untrusted bytes the way the stack meets them
# (files, launch/params text, MCAP, Foxglove frames, CDR messages).
#  - ALPHANAV_FUZZ=ON (clang; scripts/fuzz.sh adds ASan + UBSan): libFuzzer binaries.
#  - otherwise: the same sources with replay_main.cpp, which the tests run over
#    the kept findings (tests/hostile/fuzz/<target>/) and the seeds (fuzz/seeds/).
set(ALPHANAV_FUZZ_TARGETS
  fuzz_params_yaml fuzz_launch_yaml fuzz_map_files fuzz_compressed_depth fuzz_mcap fuzz_foxglove_client
  fuzz_messages)
set(fuzz_params_yaml_LIBS alphanav_runtime)
set(fuzz_launch_yaml_LIBS alphanav_runtime)
set(fuzz_map_files_LIBS alphanav_map_io)
set(fuzz_compressed_depth_LIBS alphanav_depth_filters)
set(fuzz_mcap_LIBS alphanav_mcap)
set(fuzz_foxglove_client_LIBS alphanav_foxglove)
set(fuzz_messages_LIBS alphanav_ros_conversions alphanav_costmap_2d alphanav_msgs)
foreach(t ${ALPHANAV_FUZZ_TARGETS})
  if(ALPHANAV_FUZZ)
    add_executable(${t} ${t}.cpp)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  else()
    set(t_exe ${t}_replay)
    add_executable(${t_exe} ${t}.cpp replay_main.cpp)
    target_link_libraries(${t_exe} PRIVATE ${${t}_LIBS} alphanav_warnings)
    continue()
  endif()
  target_link_libraries(${t} PRIVATE ${${t}_LIBS})
endforeach()
# fuzz_messages runs costmap_builder's message checks (components/costmap_builder/depth_messages.hpp).
foreach(t fuzz_messages fuzz_messages_replay)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/components)
  endif()
endforeach()
if(ALPHANAV_FUZZ)
  add_custom_target(fuzz_all DEPENDS ${ALPHANAV_FUZZ_TARGETS})
endif()
