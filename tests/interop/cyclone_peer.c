/* The Cyclone DDS side of the interop test: a plain Cyclone application using
 * types compiled by Cyclone's own idlc from our IDL, named as ROS 2 names
 * them on the wire. It checks what a ROS 2 node on rmw_cyclonedds would see:
 * the alphanav participant's USER_DATA "enclave=/;", std_msgs/String on
 * rt/interop_chatter, the latched OccupancyGrid on rt/interop_map (arriving
 * late), and it publishes a PoseStamped goal on rt/interop_goal. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geometry_msgs/msg/PoseStamped.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "std_msgs/msg/String.h"

static dds_entity_t topic_named(dds_entity_t pp, const dds_topic_descriptor_t* desc, const char* type_name,
                                const char* topic) {
  static dds_topic_descriptor_t copies[8];
  static int used = 0;
  dds_topic_descriptor_t* d = &copies[used++];
  /* The descriptor's members are const: copy it byte-wise, then swap the name
   * for the one ROS 2 puts on the wire. */
  memcpy((void*)d, desc, sizeof *d);
  memcpy((void*)&d->m_typename, &type_name, sizeof type_name);
  dds_entity_t t = dds_create_topic(pp, d, topic, NULL, NULL);
  if (t < 0) {
    fprintf(stderr, "cyclone_peer: create_topic %s: %s\n", topic, dds_strretcode(t));
    exit(2);
  }
  return t;
}

static int found_enclave(dds_entity_t pp) {
  dds_entity_t rd = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  void* samples[16] = {0};
  dds_sample_info_t infos[16];
  int found = 0;
  dds_return_t n = dds_read(rd, samples, infos, 16, 16);
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    dds_builtintopic_participant_t* p = samples[i];
    void* ud = NULL;
    size_t sz = 0;
    if (p->qos && dds_qget_userdata(p->qos, &ud, &sz) && ud) {
      if (sz >= 10 && memcmp(ud, "enclave=/;", 10) == 0) found = 1;
      dds_free(ud);
    }
  }
  if (n > 0) dds_return_loan(rd, samples, n);
  dds_delete(rd);
  return found;
}

int main(void) {
  /* As rmw_cyclonedds: the domain is ROS_DOMAIN_ID (default 0). */
  const char* domain_env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_env && *domain_env ? (dds_domainid_t)atoi(domain_env) : 0;
  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "cyclone_peer: create_participant: %s\n", dds_strretcode(pp));
    return 2;
  }
  dds_qos_t* reliable = dds_create_qos();
  dds_qset_reliability(reliable, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(reliable, DDS_HISTORY_KEEP_LAST, 10);
  dds_qos_t* latched = dds_create_qos();
  dds_qset_reliability(latched, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(latched, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(latched, DDS_HISTORY_KEEP_LAST, 1);

  dds_entity_t chatter_t =
      topic_named(pp, &std_msgs_msg_String_desc, "std_msgs::msg::dds_::String_", "rt/interop_chatter");
  dds_entity_t map_t =
      topic_named(pp, &nav_msgs_msg_OccupancyGrid_desc, "nav_msgs::msg::dds_::OccupancyGrid_", "rt/interop_map");
  dds_entity_t goal_t =
      topic_named(pp, &geometry_msgs_msg_PoseStamped_desc, "geometry_msgs::msg::dds_::PoseStamped_", "rt/interop_goal");
  dds_entity_t chatter_r = dds_create_reader(pp, chatter_t, reliable, NULL);
  dds_entity_t goal_w = dds_create_writer(pp, goal_t, reliable, NULL);

  int chatter_ok = 0, map_ok = 0, enclave_ok = 0;
  dds_entity_t map_r = 0;
  for (int tick = 0; tick < 250 && !(chatter_ok >= 3 && map_ok && enclave_ok); ++tick) {
    void* s[1] = {NULL};
    dds_sample_info_t info;
    while (dds_take(chatter_r, s, &info, 1, 1) > 0) {
      std_msgs_msg_String* m = s[0];
      if (info.valid_data && strncmp(m->data, "hello ", 6) == 0) {
        if (chatter_ok < 3) printf("cyclone_peer: chatter '%s'\n", m->data);
        ++chatter_ok;
      }
      dds_return_loan(chatter_r, s, 1);
      s[0] = NULL;
    }
    /* The map reader joins only after chatter flows: the grid was published
     * long before, so only TRANSIENT_LOCAL durability can deliver it. */
    if (chatter_ok >= 3 && map_r == 0) map_r = dds_create_reader(pp, map_t, latched, NULL);
    if (map_r > 0) {
      while (dds_take(map_r, s, &info, 1, 1) > 0) {
        nav_msgs_msg_OccupancyGrid* g = s[0];
        if (info.valid_data) {
          int ok = strcmp(g->header.frame_id, "map") == 0 && g->header.stamp.sec == 12 &&
                   g->header.stamp.nanosec == 345 && g->info.width == 4 && g->info.height == 3 &&
                   g->info.resolution == 0.05f && g->info.origin.position.x == -1.0 && g->data._length == 12;
          for (uint32_t i = 0; ok && i < 12; ++i) ok = g->data._buffer[i] == (i == 5 ? -1 : (int8_t)(i * 9));
          printf("cyclone_peer: map %ux%u frame=%s %s\n", g->info.width, g->info.height, g->header.frame_id,
                 ok ? "matches" : "DIFFERS");
          if (!ok) return 1;
          map_ok = 1;
        }
        dds_return_loan(map_r, s, 1);
        s[0] = NULL;
      }
    }
    if (!enclave_ok) enclave_ok = found_enclave(pp);
    dds_sleepfor(DDS_MSECS(100));
  }
  printf("cyclone_peer: chatter=%d map=%d enclave=%d\n", chatter_ok, map_ok, enclave_ok);
  if (!(chatter_ok >= 3 && map_ok && enclave_ok)) return 1;

  geometry_msgs_msg_PoseStamped goal;
  memset(&goal, 0, sizeof goal);
  goal.header.frame_id = "map";
  goal.header.stamp.sec = 7;
  goal.pose.position.x = 1.5;
  goal.pose.position.y = -2.25;
  goal.pose.orientation.w = 1.0;
  for (int i = 0; i < 20; ++i) {
    dds_write(goal_w, &goal);
    dds_sleepfor(DDS_MSECS(100));
  }
  dds_delete(pp);
  dds_delete_qos(reliable);
  dds_delete_qos(latched);
  printf("cyclone_peer: done\n");
  return 0;
}
