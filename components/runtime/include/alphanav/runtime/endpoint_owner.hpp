// What an endpoint (publisher, subscription, service, client, timer) needs of
// its node: the DDS context, the node's strand, and its name for the graph.
// Endpoints hold these by value/shared_ptr, so one may outlive its node safely.
#pragma once

#include <memory>
#include <string>

#include "alphanav/runtime/names.hpp"

namespace alphanav::runtime {

class Context;
class Strand;

struct EndpointOwner {
  std::shared_ptr<Context> context;
  std::shared_ptr<Strand> strand;
  std::string node_namespace;
  std::string node_name;
  /// The node's logger ("ns.node"), for an endpoint's own log lines: they go to the node's /rosout.
  std::string logger_name() const { return node_logger_name(node_namespace, node_name); }
};

}  // namespace alphanav::runtime
