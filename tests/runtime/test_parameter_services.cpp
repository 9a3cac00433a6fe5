// A node's parameter services and /parameter_events, called as rmw_fastrtps
// and rclcpp's parameter client call them: a plain Fast DDS participant with
// rmw_style request/reply (tests/planner_server/rmw_style_service.hpp), no
// runtime code on the client side.
#include <catch2/catch.hpp>

#include <rcl_interfaces/msg/ParameterEventPubSubTypes.h>
#include <rcl_interfaces/msg/ParameterType.h>
#include <rcl_interfaces/srv/DescribeParametersPubSubTypes.h>
#include <rcl_interfaces/srv/GetParameterTypesPubSubTypes.h>
#include <rcl_interfaces/srv/GetParametersPubSubTypes.h>
#include <rcl_interfaces/srv/ListParametersPubSubTypes.h>
#include <rcl_interfaces/srv/SetParametersAtomicallyPubSubTypes.h>
#include <rcl_interfaces/srv/SetParametersPubSubTypes.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <mutex>

#include "../planner_server/rmw_style_service.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;
namespace ri = rcl_interfaces;
namespace types = rcl_interfaces::msg::ParameterType_Constants;

namespace {

// A node with parameters of each kind: two dynamic, one read at start only, nested ones.
class ProbeNode : public Node {
 public:
  ProbeNode() : Node({"param_probe", "/pt", {}, {}, nullptr}) {
    declare_parameter("rate", 1.0, describe("[Hz] how often").range(0.1, 10.0).dynamic());
    declare_parameter<std::string>("mode", "a", describe("which way").choices({"a", "b"}).dynamic());
    declare_parameter<std::int64_t>("fixed", 2, describe("read at start").at_least(0));
    declare_parameter("layer.max_range", 4.0, describe("[m] range").dynamic());
    declare_parameter("layer.sub.x", true, describe("a flag"));
    // Mode b only at a rate up to 5 Hz: a rule across two parameters, checked by the node.
    on_set_ = on_set_parameters([this](const std::vector<ParameterChange>& changes) {
      std::lock_guard<std::mutex> lock(mutex);
      ++calls;
      double rate = parameters().get<double>("rate");
      std::string mode = parameters().get<std::string>("mode");
      for (const auto& c : changes) {
        if (c.name == "rate") rate = std::get<double>(c.value);
        if (c.name == "mode") mode = std::get<std::string>(c.value);
      }
      return mode == "b" && rate > 5.0 ? std::string("mode b needs a rate of at most 5 Hz") : std::string();
    });
  }
  std::mutex mutex;
  int calls = 0;
  SetParametersHandle on_set_;
};

template <class S>
using RawService = rmw_style::Service<typename S::Request, typename S::Response>;

ri::msg::ParameterValue double_value(double d) {
  ri::msg::ParameterValue v;
  v.type(types::PARAMETER_DOUBLE);
  v.double_value(d);
  return v;
}
ri::msg::Parameter param(const std::string& name, ri::msg::ParameterValue v) {
  ri::msg::Parameter p;
  p.name(name);
  p.value(v);
  return p;
}

}  // namespace

TEST_CASE("parameter services: list, get, types, describe and set as rclcpp answers them, with the declared checks") {
  ProbeNode node;
  node.start();
  rmw_style::Participant client;
  const std::string base = "/pt/param_probe/";
  RawService<ri::srv::ListParameters> list(client, base + "list_parameters",
                                           new ri::srv::ListParameters_RequestPubSubType(),
                                           new ri::srv::ListParameters_ResponsePubSubType());
  RawService<ri::srv::GetParameters> get(client, base + "get_parameters",
                                         new ri::srv::GetParameters_RequestPubSubType(),
                                         new ri::srv::GetParameters_ResponsePubSubType());
  RawService<ri::srv::GetParameterTypes> get_types(client, base + "get_parameter_types",
                                                   new ri::srv::GetParameterTypes_RequestPubSubType(),
                                                   new ri::srv::GetParameterTypes_ResponsePubSubType());
  RawService<ri::srv::DescribeParameters> describe(client, base + "describe_parameters",
                                                   new ri::srv::DescribeParameters_RequestPubSubType(),
                                                   new ri::srv::DescribeParameters_ResponsePubSubType());
  RawService<ri::srv::SetParameters> set(client, base + "set_parameters",
                                         new ri::srv::SetParameters_RequestPubSubType(),
                                         new ri::srv::SetParameters_ResponsePubSubType());
  RawService<ri::srv::SetParametersAtomically> set_atomically(
      client, base + "set_parameters_atomically", new ri::srv::SetParametersAtomically_RequestPubSubType(),
      new ri::srv::SetParametersAtomically_ResponsePubSubType());
  REQUIRE(list.wait_matched(60s));
  REQUIRE(get.wait_matched(60s));
  REQUIRE(get_types.wait_matched(60s));
  REQUIRE(describe.wait_matched(60s));
  REQUIRE(set.wait_matched(60s));
  REQUIRE(set_atomically.wait_matched(60s));

  // A parameter's value as a client reads it (get_parameters), not from the
  // node's store across threads.
  auto value_of = [&](const std::string& name) {
    ri::srv::GetParameters::Request req;
    req.names({name});
    ri::srv::GetParameters::Response res;
    REQUIRE(get.call(req, res));
    REQUIRE(res.values().size() == 1);
    return res.values()[0];
  };
  // /parameter_events, read as rclcpp's ParameterEventHandler reads it.
  namespace fdds = eprosima::fastdds::dds;
  fdds::TypeSupport event_type(new ri::msg::ParameterEventPubSubType());
  REQUIRE(event_type.register_type(client.dds) == ReturnCode_t::RETCODE_OK);
  fdds::DataReaderQos eq = client.subscriber->get_default_datareader_qos();
  eq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  eq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  eq.history().depth = 1000;
  fdds::DataReader* events = client.subscriber->create_datareader(
      client.dds->create_topic("rt/parameter_events", event_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT), eq);
  REQUIRE(events != nullptr);

  SECTION("list_parameters: every name, the prefixes, and a depth below a prefix") {
    ri::srv::ListParameters::Request req;
    ri::srv::ListParameters::Response res;
    REQUIRE(list.call(req, res));
    CHECK(res.result().names() == std::vector<std::string>{"fixed", "layer.max_range", "layer.sub.x", "mode", "rate"});
    CHECK(res.result().prefixes() == std::vector<std::string>{"layer", "layer.sub"});
    req.prefixes({"layer"});
    req.depth(1);
    REQUIRE(list.call(req, res));
    CHECK(res.result().names() == std::vector<std::string>{"layer.max_range"});
    req.prefixes({});
    req.depth(1);  // top level only
    REQUIRE(list.call(req, res));
    CHECK(res.result().names() == std::vector<std::string>{"fixed", "mode", "rate"});
  }
  SECTION("get_parameters and get_parameter_types: values and codes; an unknown name gets none") {
    ri::srv::GetParameters::Request req;
    ri::srv::GetParameters::Response res;
    req.names({"rate", "mode", "fixed", "layer.sub.x"});
    REQUIRE(get.call(req, res));
    REQUIRE(res.values().size() == 4);
    CHECK(res.values()[0].type() == types::PARAMETER_DOUBLE);
    CHECK(res.values()[0].double_value() == 1.0);
    CHECK(res.values()[1].string_value() == "a");
    CHECK(res.values()[2].integer_value() == 2);
    CHECK(res.values()[3].bool_value());
    req.names({"rate", "nope"});
    REQUIRE(get.call(req, res));
    CHECK(res.values().empty());
    ri::srv::GetParameterTypes::Request treq;
    ri::srv::GetParameterTypes::Response tres;
    treq.names({"fixed", "layer.sub.x"});
    REQUIRE(get_types.call(treq, tres));
    CHECK(tres.types() == std::vector<std::uint8_t>{types::PARAMETER_INTEGER, types::PARAMETER_BOOL});
    treq.names({"fixed", "nope"});
    REQUIRE(get_types.call(treq, tres));
    CHECK(tres.types().empty());  // as rclcpp: an undeclared name, no types at all
  }
  SECTION("describe_parameters: descriptions, ranges, choices, read_only") {
    ri::srv::DescribeParameters::Request req;
    ri::srv::DescribeParameters::Response res;
    req.names({"rate", "mode", "fixed"});
    REQUIRE(describe.call(req, res));
    REQUIRE(res.descriptors().size() == 3);
    const auto& rate = res.descriptors()[0];
    CHECK(rate.name() == "rate");
    CHECK(rate.type() == types::PARAMETER_DOUBLE);
    CHECK(rate.description() == "[Hz] how often");
    CHECK_FALSE(rate.read_only());
    REQUIRE(rate.floating_point_range().size() == 1);
    CHECK(rate.floating_point_range()[0].from_value() == 0.1);
    CHECK(rate.floating_point_range()[0].to_value() == 10.0);
    CHECK(res.descriptors()[1].additional_constraints() == "one of: a, b");
    const auto& fixed = res.descriptors()[2];
    CHECK(fixed.read_only());
    REQUIRE(fixed.integer_range().size() == 1);
    CHECK(fixed.integer_range()[0].from_value() == 0);
  }
  SECTION("set_parameters: each checked as a params file is, applied by the node, announced on /parameter_events") {
    // Until our reader has matched the node's writer (which its own match
    // does not tell), events are lost: set rate to 1.5 until one arrives.
    auto take_changes = [&](std::vector<ri::msg::ParameterEvent>& into) {
      ri::msg::ParameterEvent e;
      fdds::SampleInfo si;
      while (events->take_next_sample(&e, &si) == ReturnCode_t::RETCODE_OK)
        if (si.valid_data && !e.changed_parameters().empty()) into.push_back(e);
    };
    std::vector<ri::msg::ParameterEvent> seen;
    for (int i = 0; i < 300 && seen.empty(); ++i) {
      ri::srv::SetParameters::Request probe;
      probe.parameters({param("rate", double_value(1.5))});
      ri::srv::SetParameters::Response ok;
      REQUIRE(set.call(probe, ok));
      REQUIRE(ok.results().at(0).successful());
      events->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 200000000));
      take_changes(seen);
    }
    REQUIRE(!seen.empty());
    seen.clear();
    int calls_before = 0;
    {
      std::lock_guard<std::mutex> lock(node.mutex);
      calls_before = node.calls;
    }
    ri::msg::ParameterValue text;
    text.type(types::PARAMETER_STRING);
    text.string_value("x");
    ri::msg::ParameterValue integer;
    integer.type(types::PARAMETER_INTEGER);
    integer.integer_value(3);
    ri::msg::ParameterValue unset;
    ri::srv::SetParameters::Request req;
    req.parameters({param("rate", double_value(2.5)), param("rate", double_value(20.0)), param("fixed", integer),
                    param("nope", double_value(1.0)), param("rate", text), param("rate", unset),
                    param("layer.max_range", integer)});
    ri::srv::SetParameters::Response res;
    REQUIRE(set.call(req, res));
    REQUIRE(res.results().size() == 7);
    CHECK(res.results()[0].successful());
    CHECK_FALSE(res.results()[1].successful());
    CHECK_THAT(res.results()[1].reason(), Catch::Contains("'rate'") && Catch::Contains("above the maximum 10"));
    CHECK_THAT(res.results()[2].reason(), Catch::Contains("'fixed'") && Catch::Contains("read-only"));
    CHECK_THAT(res.results()[3].reason(), Catch::Contains("'nope'") && Catch::Contains("not declared"));
    CHECK_THAT(res.results()[4].reason(), Catch::Contains("must be double") && Catch::Contains("string"));
    CHECK_THAT(res.results()[5].reason(), Catch::Contains("undeclared"));
    CHECK(res.results()[6].successful());  // an integer for a double, as in a params file
    CHECK(value_of("rate").double_value() == 2.5);
    CHECK(value_of("layer.max_range").double_value() == 3.0);
    {
      std::lock_guard<std::mutex> lock(node.mutex);
      CHECK(node.calls - calls_before == 2);  // only the two that passed the checks reached the node
    }
    // Both changes announced, each in its own event, by the node's full name.
    for (int i = 0; i < 600 && seen.size() < 2; ++i) {
      take_changes(seen);
      if (seen.size() < 2) events->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
    }
    REQUIRE(seen.size() == 2);
    CHECK(seen[0].node() == "/pt/param_probe");
    CHECK(seen[0].changed_parameters()[0].name() == "rate");
    CHECK(seen[0].changed_parameters()[0].value().double_value() == 2.5);
    CHECK(seen[1].changed_parameters()[0].name() == "layer.max_range");
    CHECK(seen[0].stamp().sec() > 0);
  }
  SECTION("set_parameters_atomically: all or none, the node's cross-parameter rule included") {
    ri::msg::ParameterValue b;
    b.type(types::PARAMETER_STRING);
    b.string_value("b");
    ri::srv::SetParametersAtomically::Request req;
    ri::srv::SetParametersAtomically::Response res;
    req.parameters({param("rate", double_value(6.0)), param("mode", b)});
    REQUIRE(set_atomically.call(req, res));
    CHECK_FALSE(res.result().successful());
    CHECK(res.result().reason() == "mode b needs a rate of at most 5 Hz");
    CHECK(value_of("rate").double_value() == 1.0);  // neither applied
    CHECK(value_of("mode").string_value() == "a");
    req.parameters({param("rate", double_value(4.0)), param("mode", b), param("fixed", double_value(1.0))});
    REQUIRE(set_atomically.call(req, res));
    CHECK_FALSE(res.result().successful());  // fixed is read-only: the whole set refused
    CHECK(value_of("rate").double_value() == 1.0);
    req.parameters({param("rate", double_value(4.0)), param("mode", b)});
    REQUIRE(set_atomically.call(req, res));
    CHECK(res.result().successful());
    CHECK(value_of("rate").double_value() == 4.0);
    CHECK(value_of("mode").string_value() == "b");
  }
  node.stop();
}
