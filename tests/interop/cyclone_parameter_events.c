/* /parameter_events read as a ROS 2 tool on rmw_cyclonedds reads it
 * (rclcpp's ParameterEventHandler, `ros2 param` watchers):
 * rcl_interfaces/msg/ParameterEvent, reliable, volatile, keep last 1000, types
 * from Cyclone's idlc. Exit 0 once node argv[1] announces parameter argv[2]
 * changed to the string argv[3], within 60 s. */
#include "cyclone_ros.h"
#include "rcl_interfaces/msg/ParameterEvent.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s NODE PARAMETER STRING_VALUE\n", argv[0]);
    return 2;
  }
  dds_entity_t pp = cyclone_ros_participant("cyclone_parameter_events");
  dds_qos_t* qos = cyclone_ros_qos(0, 1000);  // rmw_qos_profile_parameter_events
  dds_entity_t reader = cyclone_ros_reader("cyclone_parameter_events", pp, &rcl_interfaces_msg_ParameterEvent_desc,
                                           "rcl_interfaces::msg::dds_::ParameterEvent_", "rt/parameter_events", qos);
  int found = 0, events = 0;
  for (int tick = 0; tick < 600 && !found; ++tick) {
    void* s[1] = {NULL};
    dds_sample_info_t info;
    while (!found && dds_take(reader, s, &info, 1, 1) > 0) {
      const rcl_interfaces_msg_ParameterEvent* e = s[0];
      if (info.valid_data) {
        ++events;
        for (uint32_t i = 0; i < e->changed_parameters._length; ++i) {
          const rcl_interfaces_msg_Parameter* p = &e->changed_parameters._buffer[i];
          if (strcmp(e->node, argv[1]) == 0 && strcmp(p->name, argv[2]) == 0 && p->value.type == 4 &&
              strcmp(p->value.string_value, argv[3]) == 0 && e->stamp.sec > 0) {
            printf("cyclone_parameter_events: %s changed %s to '%s'\n", e->node, p->name, p->value.string_value);
            found = 1;
          }
        }
      }
      dds_return_loan(reader, s, 1);
      s[0] = NULL;
    }
    if (!found) dds_sleepfor(DDS_MSECS(100));
  }
  printf("cyclone_parameter_events: %d event(s), the change %s\n", events, found ? "found" : "NOT found");
  dds_delete_qos(qos);
  dds_delete(pp);
  return found ? 0 : 1;
}
