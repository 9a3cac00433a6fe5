/* What the Cyclone DDS test programs share: a participant as rmw_cyclonedds
 * makes one (domain ROS_DOMAIN_ID, default 0), and a reader of a ROS 2 topic
 * whose type idlc compiled from our IDL, under the DDS type name ROS 2 puts on
 * the wire ("pkg::msg::dds_::Name_"). Exits 2 when DDS refuses either. */
#ifndef ALPHANAV_TESTS_INTEROP_CYCLONE_ROS_H_
#define ALPHANAV_TESTS_INTEROP_CYCLONE_ROS_H_

#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static inline dds_entity_t cyclone_ros_participant(const char* program) {
  const char* domain_env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_env && *domain_env ? (dds_domainid_t)atoi(domain_env) : 0;
  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "%s: create_participant: %s\n", program, dds_strretcode(pp));
    exit(2);
  }
  return pp;
}

/* Reliable, `transient` local or volatile, keep last `depth`: the caller deletes it. */
static inline dds_qos_t* cyclone_ros_qos(int transient, int32_t depth) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  if (transient) dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

static inline dds_entity_t cyclone_ros_reader(const char* program, dds_entity_t pp, const dds_topic_descriptor_t* type,
                                              const char* dds_type_name, const char* topic, const dds_qos_t* qos) {
  /* The descriptor's members are const: a copy, with the name swapped for ROS 2's. Kept for the reader's life. */
  dds_topic_descriptor_t* desc = malloc(sizeof *desc);
  memcpy(desc, type, sizeof *desc);
  memcpy((void*)&desc->m_typename, &dds_type_name, sizeof dds_type_name);
  dds_entity_t t = dds_create_topic(pp, desc, topic, qos, NULL);
  dds_entity_t reader = t < 0 ? t : dds_create_reader(pp, t, qos, NULL);
  if (reader < 0) {
    fprintf(stderr, "%s: reader of %s: %s\n", program, topic, dds_strretcode(reader));
    exit(2);
  }
  return reader;
}

#endif /* ALPHANAV_TESTS_INTEROP_CYCLONE_ROS_H_ */
