/* /parameter_events read as a ROS 2 tool on rmw_cyclonedds reads it
 * (rclcpp's ParameterEventHandler, `ros2 param` watchers):
 * rcl_interfaces/msg/ParameterEvent, reliable, volatile, keep last 1000, types
 * from Cyclone's idlc. Exit 0 once node argv[1] announces parameter argv[2]
 * changed to the string argv[3], within 60 s. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rcl_interfaces/msg/ParameterEvent.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s NODE PARAMETER STRING_VALUE\n", argv[0]);
    return 2;
  }
  const char* domain_env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_env && *domain_env ? (dds_domainid_t)atoi(domain_env) : 0;
  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) return 2;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1000);
  dds_topic_descriptor_t desc;
  memcpy(&desc, &rcl_interfaces_msg_ParameterEvent_desc, sizeof desc);
  const char* type_name = "rcl_interfaces::msg::dds_::ParameterEvent_";
  memcpy((void*)&desc.m_typename, &type_name, sizeof type_name);
  dds_entity_t topic = dds_create_topic(pp, &desc, "rt/parameter_events", qos, NULL);
  dds_entity_t reader = topic < 0 ? topic : dds_create_reader(pp, topic, qos, NULL);
  if (reader < 0) {
    fprintf(stderr, "cyclone_parameter_events: reader: %s\n", dds_strretcode(reader));
    return 2;
  }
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
