/* /rosout read as a ROS 2 tool on rmw_cyclonedds reads it (rqt_console,
 * `ros2 topic echo /rosout`): rcl_interfaces/msg/Log with rcl's rosout QoS
 * (reliable, transient local, keep last 1000), types from Cyclone's idlc.
 * Exit 0 once a line of logger argv[1] containing argv[2] arrived at INFO
 * with its stamp, file, function and line, within 60 s. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rcl_interfaces/msg/Log.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s LOGGER TEXT\n", argv[0]);
    return 2;
  }
  const char* domain_env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_env && *domain_env ? (dds_domainid_t)atoi(domain_env) : 0;
  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) return 2;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1000);
  dds_topic_descriptor_t desc;
  memcpy(&desc, &rcl_interfaces_msg_Log_desc, sizeof desc);
  const char* type_name = "rcl_interfaces::msg::dds_::Log_";
  memcpy((void*)&desc.m_typename, &type_name, sizeof type_name);
  dds_entity_t topic = dds_create_topic(pp, &desc, "rt/rosout", qos, NULL);
  dds_entity_t reader = topic < 0 ? topic : dds_create_reader(pp, topic, qos, NULL);
  if (reader < 0) {
    fprintf(stderr, "cyclone_rosout_reader: reader: %s\n", dds_strretcode(reader));
    return 2;
  }
  int found = 0, lines = 0;
  for (int tick = 0; tick < 600 && !found; ++tick) {
    void* s[1] = {NULL};
    dds_sample_info_t info;
    while (!found && dds_take(reader, s, &info, 1, 1) > 0) {
      const rcl_interfaces_msg_Log* m = s[0];
      if (info.valid_data) {
        ++lines;
        if (lines <= 3) printf("cyclone_rosout_reader: seen [%s] %s\n", m->name, m->msg);
        if (strcmp(m->name, argv[1]) == 0 && strstr(m->msg, argv[2]) != NULL) {
          const size_t n = strlen(m->file);
          const int ok = m->level == 20 && m->stamp.sec > 0 && n > 4 && strcmp(m->file + n - 4, ".cpp") == 0 &&
                         m->function[0] != '\0' && m->line > 0;
          printf("cyclone_rosout_reader: [%u] [%s] %s (%s:%u %s) %s\n", m->level, m->name, m->msg, m->file, m->line,
                 m->function, ok ? "as expected" : "FIELDS WRONG");
          if (!ok) return 1;
          found = 1;
        }
      }
      dds_return_loan(reader, s, 1);
      s[0] = NULL;
    }
    if (!found) dds_sleepfor(DDS_MSECS(100));
  }
  printf("cyclone_rosout_reader: %d line(s), '%s' from %s %s\n", lines, argv[2], argv[1], found ? "found" : "NOT found");
  dds_delete_qos(qos);
  dds_delete(pp);
  return found ? 0 : 1;
}
