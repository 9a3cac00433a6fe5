add_executable(alphanav
  main.cpp
  run_command.cpp
)
target_link_libraries(alphanav PRIVATE alphanav_components alphanav_runtime alphanav_warnings)
set_target_properties(alphanav PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
