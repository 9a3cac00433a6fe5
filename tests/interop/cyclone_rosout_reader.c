/* /rosout read as a ROS 2 tool on rmw_cyclonedds reads it (rqt_console,
 * `ros2 topic echo /rosout`): rcl_interfaces/msg/Log with rcl's rosout QoS
 * (reliable, transient local, keep last 1000), types from Cyclone's idlc.
 * Exit 0 once a line of logger argv[1] containing argv[2] arrived at INFO
 * with its stamp, file, function and line, within 60 s. */
#include "cyclone_ros.h"
#include "rcl_interfaces/msg/Log.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s LOGGER TEXT\n", argv[0]);
    return 2;
  }
  dds_entity_t pp = cyclone_ros_participant("cyclone_rosout_reader");
  dds_qos_t* qos = cyclone_ros_qos(1, 1000);  // rcl's rosout QoS
  dds_entity_t reader = cyclone_ros_reader("cyclone_rosout_reader", pp, &rcl_interfaces_msg_Log_desc,
                                           "rcl_interfaces::msg::dds_::Log_", "rt/rosout", qos);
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
  printf("cyclone_rosout_reader: %d line(s), '%s' from %s %s\n", lines, argv[2], argv[1],
         found ? "found" : "NOT found");
  dds_delete_qos(qos);
  dds_delete(pp);
  return found ? 0 : 1;
}
