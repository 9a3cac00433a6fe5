/* Reads ros_discovery_info as a ROS 2 node on rmw_cyclonedds does, in the
 * Gid layout it was compiled for (types from Cyclone's idlc: Jazzy's 16-byte
 * Gid, or Humble's 24): exit 0 once a participant announces the node named by
 * argv[1] with a writer, its Gid that participant's GUID (a 24-byte one
 * zero-padded), within 60 s. With argv[2] TOPIC and argv[3] USER_DATA, the
 * writer of DDS topic TOPIC must also carry that endpoint USER_DATA ("" for
 * none): Jazzy's "typehash=RIHS01_<hex>;", as `ros2 topic info -v` reads it. */
#include "cyclone_ros.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"

#define GID_SIZE sizeof(((rmw_dds_common_msg_Gid*)0)->data)

/* Whether `gid` names a participant this reader has discovered. */
static int known_participant(dds_entity_t pp, const rmw_dds_common_msg_Gid* gid) {
  for (size_t i = 16; i < GID_SIZE; ++i)
    if (gid->data[i] != 0) return 0;
  dds_entity_t rd = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  void* samples[32] = {0};
  dds_sample_info_t infos[32];
  int found = 0;
  dds_return_t n = dds_read(rd, samples, infos, 32, 32);
  for (int i = 0; i < n; ++i) {
    const dds_builtintopic_participant_t* p = samples[i];
    if (infos[i].valid_data && memcmp(p->key.v, gid->data, 16) == 0) found = 1;
  }
  if (n > 0) dds_return_loan(rd, samples, n);
  dds_delete(rd);
  return found;
}

/* 1 once a writer of `topic` was discovered with exactly `want` as its USER_DATA, -1 with other USER_DATA, 0 before. */
static int writer_user_data(dds_entity_t pp, const char* topic, const char* want) {
  dds_entity_t rd = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  void* samples[64] = {0};
  dds_sample_info_t infos[64];
  int result = 0;
  dds_return_t n = dds_read(rd, samples, infos, 64, 64);
  for (int i = 0; i < n; ++i) {
    const dds_builtintopic_endpoint_t* e = samples[i];
    if (!infos[i].valid_data || strcmp(e->topic_name, topic) != 0) continue;
    void* ud = NULL;
    size_t sz = 0;
    if (e->qos == NULL || !dds_qget_userdata(e->qos, &ud, &sz)) sz = 0;
    const int same = sz == strlen(want) && (sz == 0 || memcmp(ud, want, sz) == 0);
    printf("cyclone_graph_reader: writer of %s, USER_DATA '%.*s' %s\n", topic, (int)sz, ud ? (const char*)ud : "",
           same ? "as expected" : "DIFFERS");
    result = same ? 1 : -1;
    if (ud) dds_free(ud);
  }
  if (n > 0) dds_return_loan(rd, samples, n);
  dds_delete(rd);
  return result;
}

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    fprintf(stderr, "usage: %s NODE_NAME [TOPIC USER_DATA]\n", argv[0]);
    return 2;
  }
  dds_entity_t pp = cyclone_ros_participant("cyclone_graph_reader");
  dds_qos_t* qos = cyclone_ros_qos(1, 1);  // rmw_dds_common's graph QoS
  dds_entity_t reader =
      cyclone_ros_reader("cyclone_graph_reader", pp, &rmw_dds_common_msg_ParticipantEntitiesInfo_desc,
                         "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_", "ros_discovery_info", qos);
  int found = 0, decoded = 0;
  for (int tick = 0; tick < 600 && !found; ++tick) {
    void* s[1] = {NULL};
    dds_sample_info_t info;
    while (!found && dds_take(reader, s, &info, 1, 1) > 0) {
      const rmw_dds_common_msg_ParticipantEntitiesInfo* m = s[0];
      if (info.valid_data) {
        ++decoded;
        for (uint32_t i = 0; i < m->node_entities_info_seq._length; ++i) {
          const rmw_dds_common_msg_NodeEntitiesInfo* n = &m->node_entities_info_seq._buffer[i];
          if (strcmp(n->node_name, argv[1]) != 0 || n->writer_gid_seq._length == 0) continue;
          found = known_participant(pp, &m->gid);
          printf("cyclone_graph_reader (%zu-byte Gid): node %s%s%s with %u writers, %u readers; participant %s\n",
                 GID_SIZE, n->node_namespace, strcmp(n->node_namespace, "/") == 0 ? "" : "/", n->node_name,
                 n->writer_gid_seq._length, n->reader_gid_seq._length, found ? "known" : "NOT KNOWN (yet)");
        }
      }
      dds_return_loan(reader, s, 1);
      s[0] = NULL;
    }
    if (!found) dds_sleepfor(DDS_MSECS(100));
  }
  printf("cyclone_graph_reader (%zu-byte Gid): %d sample(s) decoded, node %s %s\n", GID_SIZE, decoded, argv[1],
         found ? "found" : "NOT found");
  if (found && argc == 4) {
    int ud = 0;
    for (int tick = 0; tick < 600 && ud == 0; ++tick) {
      ud = writer_user_data(pp, argv[2], argv[3]);
      if (ud == 0) dds_sleepfor(DDS_MSECS(100));
    }
    found = ud == 1;
  }
  dds_delete_qos(qos);
  dds_delete(pp);
  return found ? 0 : 1;
}
