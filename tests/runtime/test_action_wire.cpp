// The action types on the wire: what a Humble reader makes of the Jazzy
// ComputePathToPose result we send. Humble's Result is {Path path; Duration
// planning_time}; Jazzy appends {uint16 error_code; string error_msg}. A
// Humble reader (rosidl_typesupport_fastrtps reads a struct's fields in
// order and stops) reads the status, the path and the planning time from our
// bytes and leaves the rest: read here field by field with plain Fast CDR,
// as that reader does, from what our type support writes.
#include <catch2/catch.hpp>

#include <nav2_msgs/action/ComputePathToPosePubSubTypes.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastrtps/rtps/common/SerializedPayload.h>

using namespace nav2_msgs::action;

TEST_CASE("a Humble-layout reader decodes the Jazzy GetResult reply: status, path, planning_time") {
  ComputePathToPose_GetResult_Response jazzy;
  jazzy.status(4);
  auto& path = jazzy.result().path();
  path.header().frame_id("map");
  path.header().stamp().sec(17);
  path.poses().resize(3);
  for (int i = 0; i < 3; ++i) path.poses()[i].pose().position().x(0.5 * i);
  jazzy.result().planning_time().sec(1);
  jazzy.result().planning_time().nanosec(250000000);
  jazzy.result().error_code(0);
  jazzy.result().error_msg("appended in Jazzy");

  ComputePathToPose_GetResult_ResponsePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&jazzy)());
  REQUIRE(type.serialize(&jazzy, &payload));

  // The Humble reader: encapsulation, then int8 status, Path, Duration, and no more.
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.length);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.read_encapsulation();
  std::int8_t status = 0;
  cdr >> status;
  nav_msgs::msg::Path humble_path;
  humble_path.deserialize(cdr);
  builtin_interfaces::msg::Duration planning_time;
  planning_time.deserialize(cdr);
  CHECK(status == 4);
  CHECK(humble_path.header().frame_id() == "map");
  CHECK(humble_path.header().stamp().sec() == 17);
  REQUIRE(humble_path.poses().size() == 3);
  CHECK(humble_path.poses()[2].pose().position().x() == 1.0);
  CHECK(planning_time.sec() == 1);
  CHECK(planning_time.nanosec() == 250000000u);
  // What the Humble reader leaves unread: Jazzy's two fields, still decodable.
  CHECK(cdr.getSerializedDataLength() < payload.length);
  std::uint16_t code = 99;
  std::string msg;
  cdr >> code >> msg;
  CHECK(code == 0);
  CHECK(msg == "appended in Jazzy");
}

TEST_CASE("the action's DDS type names are rosidl's") {
  CHECK(std::string(ComputePathToPose_SendGoal_RequestPubSubType().getName()) ==
        "nav2_msgs::action::dds_::ComputePathToPose_SendGoal_Request_");
  CHECK(std::string(ComputePathToPose_GetResult_ResponsePubSubType().getName()) ==
        "nav2_msgs::action::dds_::ComputePathToPose_GetResult_Response_");
  CHECK(std::string(ComputePathToPose_FeedbackMessagePubSubType().getName()) ==
        "nav2_msgs::action::dds_::ComputePathToPose_FeedbackMessage_");
}
