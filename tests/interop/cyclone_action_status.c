/* A Cyclone DDS reader of an action's status topic, as a ROS 2 client on
 * rmw_cyclonedds has one: action_msgs/GoalStatusArray on
 * rt<action>/_action/status, reliable, transient local, keep last 1, with
 * types from Cyclone's own idlc. It joins after the goals ended and must
 * still get the last array (transient local): exit 0 when it holds at least
 * one SUCCEEDED and one ABORTED goal, each with a stamp, within 60 s.
 * Usage: cyclone_action_status ACTION (e.g. /compute_path_to_pose) */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "action_msgs/msg/GoalStatusArray.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s ACTION\n", argv[0]);
    return 2;
  }
  char topic[256];
  snprintf(topic, sizeof topic, "rt%s/_action/status", argv[1]);
  const char* domain_env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_env && *domain_env ? (dds_domainid_t)atoi(domain_env) : 0;
  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "cyclone_action_status: create_participant: %s\n", dds_strretcode(pp));
    return 2;
  }
  /* The descriptor's members are const: copy it, then give it the name ROS 2 puts on the wire. */
  static dds_topic_descriptor_t desc;
  memcpy((void*)&desc, &action_msgs_msg_GoalStatusArray_desc, sizeof desc);
  const char* type_name = "action_msgs::msg::dds_::GoalStatusArray_";
  memcpy((void*)&desc.m_typename, &type_name, sizeof type_name);
  dds_entity_t t = dds_create_topic(pp, &desc, topic, NULL, NULL);
  if (t < 0) {
    fprintf(stderr, "cyclone_action_status: create_topic %s: %s\n", topic, dds_strretcode(t));
    return 2;
  }
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_entity_t rd = dds_create_reader(pp, t, q, NULL);
  dds_delete_qos(q);
  int succeeded = 0, aborted = 0, stamped = 1;
  const dds_time_t deadline = dds_time() + DDS_SECS(60);
  while (dds_time() < deadline && !(succeeded && aborted)) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(rd, samples, info, 1, 1);
    if (n > 0 && info[0].valid_data) {
      const action_msgs_msg_GoalStatusArray* a = samples[0];
      succeeded = aborted = 0;
      for (uint32_t i = 0; i < a->status_list._length; ++i) {
        const action_msgs_msg_GoalStatus* s = &a->status_list._buffer[i];
        if (s->status == 4) ++succeeded;
        if (s->status == 6) ++aborted;
        if (s->goal_info.stamp.sec <= 0) stamped = 0;
      }
      printf("cyclone_action_status: %u goals, %d SUCCEEDED, %d ABORTED\n", a->status_list._length, succeeded, aborted);
    }
    if (n > 0) dds_return_loan(rd, samples, n);
    if (!(succeeded && aborted)) dds_sleepfor(DDS_MSECS(20));
  }
  dds_delete(pp);
  if (!stamped) fprintf(stderr, "cyclone_action_status: a goal without an acceptance stamp\n");
  return succeeded && aborted && stamped ? 0 : 1;
}
