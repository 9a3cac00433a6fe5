# The wire truth: ROS 2 types with the rosidl field layout, plus alphanav_msgs.
# C++ is generated at build time by fastddsgen -typeros2 (type names
# pkg::msg::dds_::T_); nothing generated is committed.

find_program(FASTDDSGEN fastddsgen REQUIRED)

set(ALPHANAV_IDL_FILES
  builtin_interfaces/msg/Time.idl
  builtin_interfaces/msg/Duration.idl
  std_msgs/msg/Header.idl
  std_msgs/msg/String.idl
  geometry_msgs/msg/Point.idl
  geometry_msgs/msg/Vector3.idl
  geometry_msgs/msg/Quaternion.idl
  geometry_msgs/msg/Pose.idl
  geometry_msgs/msg/PoseStamped.idl
  geometry_msgs/msg/PoseWithCovariance.idl
  geometry_msgs/msg/PoseWithCovarianceStamped.idl
  geometry_msgs/msg/Twist.idl
  geometry_msgs/msg/TwistWithCovariance.idl
  geometry_msgs/msg/Transform.idl
  geometry_msgs/msg/TransformStamped.idl
  nav_msgs/msg/MapMetaData.idl
  nav_msgs/msg/OccupancyGrid.idl
  nav_msgs/msg/Path.idl
  nav_msgs/msg/Odometry.idl
  nav_msgs/srv/GetPlan.idl
  unique_identifier_msgs/msg/UUID.idl
  action_msgs/msg/GoalInfo.idl
  action_msgs/msg/GoalStatus.idl
  action_msgs/msg/GoalStatusArray.idl
  action_msgs/srv/CancelGoal.idl
  nav2_msgs/msg/CostmapMetaData.idl
  nav2_msgs/msg/Costmap.idl
  nav2_msgs/msg/CostmapUpdate.idl
  map_msgs/msg/OccupancyGridUpdate.idl
  nav2_msgs/action/ComputePathToPose.idl
  nav2_msgs/action/ComputePathThroughPoses.idl
  sensor_msgs/msg/RegionOfInterest.idl
  sensor_msgs/msg/Image.idl
  sensor_msgs/msg/CompressedImage.idl
  sensor_msgs/msg/CameraInfo.idl
  tf2_msgs/msg/TFMessage.idl
  rosgraph_msgs/msg/Clock.idl
  rmw_dds_common/msg/Gid.idl
  rmw_dds_common/msg/NodeEntitiesInfo.idl
  rmw_dds_common/msg/ParticipantEntitiesInfo.idl
  rcl_interfaces/msg/Log.idl
  rcl_interfaces/msg/ParameterType.idl
  rcl_interfaces/msg/ParameterValue.idl
  rcl_interfaces/msg/Parameter.idl
  rcl_interfaces/msg/FloatingPointRange.idl
  rcl_interfaces/msg/IntegerRange.idl
  rcl_interfaces/msg/ParameterDescriptor.idl
  rcl_interfaces/msg/SetParametersResult.idl
  rcl_interfaces/msg/ListParametersResult.idl
  rcl_interfaces/msg/ParameterEvent.idl
  rcl_interfaces/srv/ListParameters.idl
  rcl_interfaces/srv/GetParameters.idl
  rcl_interfaces/srv/GetParameterTypes.idl
  rcl_interfaces/srv/DescribeParameters.idl
  rcl_interfaces/srv/SetParameters.idl
  rcl_interfaces/srv/SetParametersAtomically.idl
  alphanav_msgs/msg/PlannerStats.idl
  alphanav_msgs/msg/CostmapStats.idl
  alphanav_msgs/msg/NavigationResult.idl
)


# The IDL tree as fastddsgen (and the Cyclone interop test's idlc) read it.
set(ALPHANAV_IDL_DIR "${CMAKE_CURRENT_BINARY_DIR}/idl" CACHE INTERNAL "")
set(ALPHANAV_IDL_FILES "${ALPHANAV_IDL_FILES}" CACHE INTERNAL "")
set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/gen")
set(idl_inputs "")
set(gen_sources "")
set(names_seen "")
set(traits "")
set(factories "")
foreach(rel IN LISTS ALPHANAV_IDL_FILES)
  get_filename_component(dir "${rel}" DIRECTORY)
  get_filename_component(name "${rel}" NAME_WE)
  if(name IN_LIST names_seen)
    message(FATAL_ERROR "Two IDL files are named ${name}: fastddsgen writes them to one folder")
  endif()
  list(APPEND names_seen ${name})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${rel}.in")
    configure_file("${rel}.in" "${ALPHANAV_IDL_DIR}/${rel}" @ONLY)
  else()
    configure_file("${rel}" "${ALPHANAV_IDL_DIR}/${rel}" COPYONLY)
  endif()
  list(APPEND idl_inputs "${ALPHANAV_IDL_DIR}/${rel}")
  list(APPEND gen_sources "${gen_dir}/${dir}/${name}.cxx" "${gen_dir}/${dir}/${name}PubSubTypes.cxx")
  string(REPLACE "/" "::" ns "${dir}")
  string(REGEX MATCH "^[^/]+" pkg "${dir}")
  string(APPEND traits "#include \"${dir}/${name}PubSubTypes.h\"\n")
  if(dir MATCHES "/srv$")
    foreach(part Request Response)
      string(APPEND traits "ALPHANAV_TYPE_SUPPORT(${ns}::${name}_${part}, ${ns}::${name}_${part}PubSubType)\n")
      string(APPEND factories "  make<${ns}::${name}_${part}PubSubType>,\n")
    endforeach()
    string(APPEND traits
      "namespace ${pkg} { namespace srv { struct ${name} {\n"
      "  using Request = ${name}_Request;\n  using Response = ${name}_Response;\n"
      "  static constexpr const char* kRosName = \"${dir}/${name}\";\n} ; } }\n")
  elseif(dir MATCHES "/action$")
    # rosidl's action layout: the three parts, the two services, the feedback message.
    foreach(part Goal Result Feedback SendGoal_Request SendGoal_Response GetResult_Request GetResult_Response
                 FeedbackMessage)
      string(APPEND traits "ALPHANAV_TYPE_SUPPORT(${ns}::${name}_${part}, ${ns}::${name}_${part}PubSubType)\n")
      string(APPEND factories "  make<${ns}::${name}_${part}PubSubType>,\n")
    endforeach()
    string(APPEND traits
      "namespace ${pkg} { namespace action { struct ${name} {\n"
      "  using Goal = ${name}_Goal;\n  using Result = ${name}_Result;\n  using Feedback = ${name}_Feedback;\n"
      "  using FeedbackMessage = ${name}_FeedbackMessage;\n"
      "  struct SendGoal { using Request = ${name}_SendGoal_Request; using Response = ${name}_SendGoal_Response; };\n"
      "  struct GetResult { using Request = ${name}_GetResult_Request; using Response = ${name}_GetResult_Response; };\n"
      "  static constexpr const char* kRosName = \"${dir}/${name}\";\n} ; } }\n")
  else()
    string(APPEND traits "ALPHANAV_TYPE_SUPPORT(${ns}::${name}, ${ns}::${name}PubSubType)\n")
    string(APPEND factories "  make<${ns}::${name}PubSubType>,\n")
  endif()
endforeach()

set(ALPHANAV_TYPE_SUPPORT_LINES "${traits}")
configure_file(type_support.hpp.in "${gen_dir}/alphanav/msgs/type_support.hpp" @ONLY)
set(ALPHANAV_TYPE_FACTORIES "${factories}")
configure_file(describe/type_registry.cpp.in "${gen_dir}/alphanav/msgs/type_registry.cpp" @ONLY)

add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${ALPHANAV_IDL_DIR} -DOUT_DIR=${gen_dir}
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_scratch
          "-DIDL_FILES=${ALPHANAV_IDL_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_types.cmake
  DEPENDS ${idl_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/generate_types.cmake
  COMMENT "Generating ROS 2 message types with fastddsgen -typeros2"
  VERBATIM)

# Each type's RIHS01 hash (Jazzy's endpoint USER_DATA) and ros2msg schema
# (Foxglove, MCAP), computed from the same IDL files by a build tool
# (idl_describe.cpp: rosidl's algorithm for the hash, rosbag2's encoding for the schema).
find_package(OpenSSL REQUIRED)
add_executable(idl_describe describe/idl_describe.cpp)
target_link_libraries(idl_describe PRIVATE OpenSSL::Crypto)
set_target_properties(idl_describe PROPERTIES CXX_STANDARD 17)
set(described "${gen_dir}/alphanav/msgs/type_hashes.cpp" "${gen_dir}/alphanav/msgs/type_schemas.cpp")
add_custom_command(
  OUTPUT ${described}
  COMMAND idl_describe ${described} "${ALPHANAV_IDL_DIR}" ${ALPHANAV_IDL_FILES}
  DEPENDS idl_describe ${idl_inputs}
  COMMENT "Describing the IDL types: RIHS01 hashes and ros2msg schemas"
  VERBATIM)

add_library(alphanav_msgs STATIC ${gen_sources} ${described} describe/type_hash.cpp describe/type_schema.cpp
  "${gen_dir}/alphanav/msgs/type_registry.cpp")
target_include_directories(alphanav_msgs SYSTEM PUBLIC "${gen_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(alphanav_msgs PUBLIC fastcdr fastrtps)
target_compile_options(alphanav_msgs PRIVATE -w)
set_target_properties(alphanav_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
