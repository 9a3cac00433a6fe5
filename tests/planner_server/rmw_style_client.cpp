// A GetPlan client written the way rmw_fastrtps writes one, with raw Fast DDS
// and none of alphanav's runtime (rmw_style_service.hpp): the request carries
// related_sample_identity.writer_guid = the reply reader's GUID, and the reply
// must come back with related_sample_identity = {that GUID, the request's
// sequence number}. Exit 0 for a correlated non-empty plan, 3 for a correlated
// empty one (the server's "no plan"), 1 for no correlated reply.
// Usage: rmw_style_client SERVICE SX SY GX GY
#include <nav_msgs/srv/GetPlanPubSubTypes.h>

#include <cstdio>
#include <string>

#include "rmw_style_service.hpp"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s SERVICE SX SY GX GY\n", argv[0]);
    return 2;
  }
  rmw_style::Participant p;
  rmw_style::Service<nav_msgs::srv::GetPlan_Request, nav_msgs::srv::GetPlan_Response> plan(
      p, argv[1], new nav_msgs::srv::GetPlan_RequestPubSubType(), new nav_msgs::srv::GetPlan_ResponsePubSubType());
  // Deadline 60 s, for a loaded machine.
  if (!plan.wait_matched(std::chrono::seconds(60))) std::printf("rmw_style_client: no server matched\n");
  nav_msgs::srv::GetPlan_Request req;
  req.start().header().frame_id("map");
  req.start().pose().position().x(std::stod(argv[2]));
  req.start().pose().position().y(std::stod(argv[3]));
  req.goal().header().frame_id("map");
  req.goal().pose().position().x(std::stod(argv[4]));
  req.goal().pose().position().y(std::stod(argv[5]));
  req.tolerance(0.1f);
  nav_msgs::srv::GetPlan_Response res;
  if (!plan.call(req, res)) {
    std::printf("rmw_style_client: no correlated reply\n");
    return 1;
  }
  std::printf("rmw_style_client: correlated reply with %zu poses\n", res.plan().poses().size());
  return res.plan().poses().empty() ? 3 : 0;
}
