# Wire compatibility with an independent DDS vendor: Cyclone DDS is what a ROS 2
# node on rmw_cyclonedds runs. Its types come from Cyclone's own idlc, fed the
# same IDL files, so nothing of Fast DDS' generated code is shared.
find_package(CycloneDDS QUIET)
find_program(CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONE_IDLC)
  message(WARNING "Cyclone DDS or idlc not found: the interop test is not built (apt-get install cyclonedds-dev cyclonedds-tools)")
  return()
endif()

set(cyclone_types
  builtin_interfaces/msg/Time std_msgs/msg/Header std_msgs/msg/String
  geometry_msgs/msg/Point geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseStamped
  nav_msgs/msg/MapMetaData nav_msgs/msg/OccupancyGrid
  unique_identifier_msgs/msg/UUID action_msgs/msg/GoalInfo action_msgs/msg/GoalStatus action_msgs/msg/GoalStatusArray
  rcl_interfaces/msg/Log rcl_interfaces/msg/ParameterValue rcl_interfaces/msg/Parameter rcl_interfaces/msg/ParameterEvent
  # Not exchanged: built so idlc proves it reads the constants module (PlannerStats_Constants) too.
  alphanav_msgs/msg/PlannerStats)
set(gen "${CMAKE_CURRENT_BINARY_DIR}/cyclone_gen")
# IDL identifiers may not collide with a keyword case-insensitively, so idlc
# rejects rosidl's `struct String`; the IDL 4 escape `_String` names the same
# type. Nor with each other (UUID's member `uuid`): idlc's case-sensitive mode. Fast DDS' generator accepts the original, which stays untouched.
set(cyclone_idl "${CMAKE_CURRENT_BINARY_DIR}/cyclone_idl")
foreach(t IN LISTS cyclone_types)
  file(READ "${ALPHANAV_IDL_DIR}/${t}.idl" text)
  string(REPLACE "struct String " "struct _String " text "${text}")
  file(CONFIGURE OUTPUT "${cyclone_idl}/${t}.idl" CONTENT "${text}" @ONLY)
endforeach()
set(cyclone_sources "")
foreach(t IN LISTS cyclone_types)
  get_filename_component(dir "${t}" DIRECTORY)
  add_custom_command(
    OUTPUT "${gen}/${t}.c" "${gen}/${t}.h"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${gen}/${dir}"
    COMMAND ${CYCLONE_IDLC} -f case-sensitive -x final -t -I "${cyclone_idl}" -o "${gen}/${dir}" "${cyclone_idl}/${t}.idl"
    DEPENDS "${cyclone_idl}/${t}.idl"
    COMMENT "idlc (Cyclone) ${t}.idl")
  list(APPEND cyclone_sources "${gen}/${t}.c")
endforeach()

add_library(alphanav_cyclone_types STATIC ${cyclone_sources})
target_include_directories(alphanav_cyclone_types PUBLIC "${gen}")
target_link_libraries(alphanav_cyclone_types PUBLIC CycloneDDS::ddsc)

add_executable(cyclone_peer cyclone_peer.c)
target_link_libraries(cyclone_peer PRIVATE alphanav_cyclone_types)
# The action's transient-local status, read by Cyclone after the goals ended
# (the planner_action script with this reader as its last step).
add_executable(cyclone_action_status cyclone_action_status.c)
target_link_libraries(cyclone_action_status PRIVATE alphanav_cyclone_types)

# ros_discovery_info read in each distribution's layout: Jazzy's Gid (16
# bytes, idl/) and Humble's (24, the same IDL with the array widened).
set(graph_types rmw_dds_common/msg/Gid rmw_dds_common/msg/NodeEntitiesInfo rmw_dds_common/msg/ParticipantEntitiesInfo)
foreach(distro jazzy humble)
  set(idl_dir "${CMAKE_CURRENT_BINARY_DIR}/graph_idl_${distro}")
  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/graph_gen_${distro}")
  set(sources "")
  foreach(t IN LISTS graph_types)
    file(READ "${ALPHANAV_IDL_DIR}/${t}.idl" text)
    if(distro STREQUAL "humble")
      string(REPLACE "uint8 data[16];" "uint8 data[24];" text "${text}")
    endif()
    file(CONFIGURE OUTPUT "${idl_dir}/${t}.idl" CONTENT "${text}" @ONLY)
  endforeach()
  foreach(t IN LISTS graph_types)
    add_custom_command(
      OUTPUT "${gen_dir}/${t}.c" "${gen_dir}/${t}.h"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}/rmw_dds_common/msg"
      COMMAND ${CYCLONE_IDLC} -f case-sensitive -x final -t -I "${idl_dir}" -o "${gen_dir}/rmw_dds_common/msg"
              "${idl_dir}/${t}.idl"
      DEPENDS "${idl_dir}/${t}.idl"
      COMMENT "idlc (Cyclone) ${t}.idl, ${distro} layout")
    list(APPEND sources "${gen_dir}/${t}.c")
  endforeach()
  add_executable(cyclone_graph_reader_${distro} cyclone_graph_reader.c ${sources})
  target_include_directories(cyclone_graph_reader_${distro} PRIVATE "${gen_dir}")
  target_link_libraries(cyclone_graph_reader_${distro} PRIVATE CycloneDDS::ddsc)
endforeach()
alphanav_script_test(graph_distros_cyclone 180 ${CMAKE_CURRENT_SOURCE_DIR}/run_graph_distros.sh $<TARGET_FILE:alphanav>
                     ${PROJECT_SOURCE_DIR}/params/talker_listener.yaml $<TARGET_FILE:cyclone_graph_reader_humble>
                     $<TARGET_FILE:cyclone_graph_reader_jazzy>)

# /rosout: a node's log lines, read late by Cyclone (transient local).
add_executable(cyclone_rosout_reader cyclone_rosout_reader.c)
target_link_libraries(cyclone_rosout_reader PRIVATE alphanav_cyclone_types)
alphanav_script_test(rosout_cyclone 120 ${CMAKE_CURRENT_SOURCE_DIR}/run_rosout.sh $<TARGET_FILE:alphanav>
                     ${PROJECT_SOURCE_DIR}/params/talker_listener.yaml $<TARGET_FILE:cyclone_rosout_reader>)

# Parameters: set by a raw Fast DDS client, the change seen by Cyclone on
# /parameter_events and in the talker's next /rosout line.
add_executable(cyclone_parameter_events cyclone_parameter_events.c)
target_link_libraries(cyclone_parameter_events PRIVATE alphanav_cyclone_types)
alphanav_script_test(parameters_cyclone 150 ${CMAKE_CURRENT_SOURCE_DIR}/run_parameters.sh $<TARGET_FILE:alphanav>
                     ${PROJECT_SOURCE_DIR}/params/talker_listener.yaml $<TARGET_FILE:raw_param_set>
                     $<TARGET_FILE:cyclone_parameter_events> $<TARGET_FILE:cyclone_rosout_reader>)

add_executable(alphanav_peer alphanav_peer.cpp)
target_link_libraries(alphanav_peer PRIVATE alphanav_runtime alphanav_warnings)

alphanav_script_test(interop_cyclone 90 ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh $<TARGET_FILE:alphanav_peer>
                     $<TARGET_FILE:cyclone_peer>)
alphanav_script_test(planner_action_cyclone 120 ${CMAKE_CURRENT_SOURCE_DIR}/../planner_server/run_action.sh
                     $<TARGET_FILE:alphanav> $<TARGET_FILE:rmw_style_action_client>
                     ${PROJECT_SOURCE_DIR}/params/nav2_planner.yaml $<TARGET_FILE:dds_probe>
                     $<TARGET_FILE:cyclone_action_status>)
