#include "parameter_services.hpp"

#include <algorithm>
#include <set>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/parameter_messages.hpp"
#include "alphanav/runtime/qos.hpp"
#include "alphanav/runtime/time.hpp"

namespace alphanav::runtime {

namespace {
using namespace rcl_interfaces;

std::size_t dots(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '.'));
}

// rclcpp's list_parameters: with no prefixes every name at most `depth` dots
// deep (0: any); with prefixes the names equal to one or under it ("prefix."),
// `depth` counted below the prefix; the prefixes answered are the listed
// names' own (each up to its last dot).
msg::ListParametersResult list(const std::map<std::string, ParameterValue>& values,
                               const std::vector<std::string>& prefixes, std::uint64_t depth) {
  msg::ListParametersResult out;
  std::set<std::string> seen_prefixes;
  for (const auto& [name, value] : values) {
    bool take =
        prefixes.empty() && (depth == srv::ListParameters_Request_Constants::DEPTH_RECURSIVE || dots(name) < depth);
    for (const auto& p : prefixes) {
      if (name == p) take = true;
      if (name.size() > p.size() && name.compare(0, p.size(), p) == 0 && name[p.size()] == '.')
        take = take || depth == srv::ListParameters_Request_Constants::DEPTH_RECURSIVE ||
               dots(name.substr(p.size() + 1)) < depth;
    }
    if (!take) continue;
    out.names().push_back(name);
    if (const auto last = name.rfind('.');
        last != std::string::npos && seen_prefixes.insert(name.substr(0, last)).second)
      out.prefixes().push_back(name.substr(0, last));
  }
  return out;
}
}  // namespace

ParameterServices::ParameterServices(EndpointOwner owner, std::string node_fqn, ParameterStore& store,
                                     std::shared_ptr<SetParametersSlot> callback)
    : node_fqn_(std::move(node_fqn)), store_(store), callback_(std::move(callback)) {
  events_ = std::make_shared<Publisher<msg::ParameterEvent>>(owner, "/parameter_events", QoS::parameter_events());
  const std::string base = node_fqn_ + "/";
  list_ = std::make_shared<Service<srv::ListParameters>>(
      owner, base + "list_parameters",
      [this](const srv::ListParameters::Request& req, srv::ListParameters::Response& res) {
        res.result(list(store_.values(), req.prefixes(), req.depth()));
      });
  // rclcpp answers a request naming an undeclared parameter with nothing at
  // all (no values, types, descriptors): each entry, only when all are declared.
  auto each_declared = [this](const std::vector<std::string>& names, auto&& answer) {
    if (std::all_of(names.begin(), names.end(), [this](const std::string& n) { return store_.has(n); }))
      for (const auto& n : names) answer(n, store_.values().at(n));
  };
  get_ = std::make_shared<Service<srv::GetParameters>>(
      owner, base + "get_parameters",
      [each_declared](const srv::GetParameters::Request& req, srv::GetParameters::Response& res) {
        each_declared(req.names(), [&](const std::string&, const ParameterValue& v) {
          res.values().push_back(to_parameter_value_msg(v));
        });
      });
  get_types_ = std::make_shared<Service<srv::GetParameterTypes>>(
      owner, base + "get_parameter_types",
      [each_declared](const srv::GetParameterTypes::Request& req, srv::GetParameterTypes::Response& res) {
        each_declared(req.names(), [&](const std::string&, const ParameterValue& v) {
          res.types().push_back(parameter_type_code(v));
        });
      });
  describe_ = std::make_shared<Service<srv::DescribeParameters>>(
      owner, base + "describe_parameters",
      [this, each_declared](const srv::DescribeParameters::Request& req, srv::DescribeParameters::Response& res) {
        each_declared(req.names(), [&](const std::string& n, const ParameterValue& v) {
          res.descriptors().push_back(to_descriptor_msg(n, v, *store_.descriptor(n)));
        });
      });
  set_ = std::make_shared<Service<srv::SetParameters>>(
      owner, base + "set_parameters",
      [this](const srv::SetParameters::Request& req, srv::SetParameters::Response& res) {
        for (const auto& p : req.parameters()) res.results().push_back(set({p}));  // each on its own, as rclcpp
      });
  set_atomically_ = std::make_shared<Service<srv::SetParametersAtomically>>(
      owner, base + "set_parameters_atomically",
      [this](const srv::SetParametersAtomically::Request& req, srv::SetParametersAtomically::Response& res) {
        res.result(set(req.parameters()));
      });
  for (const auto& s :
       {std::static_pointer_cast<ServiceBase>(list_), std::static_pointer_cast<ServiceBase>(get_),
        std::static_pointer_cast<ServiceBase>(get_types_), std::static_pointer_cast<ServiceBase>(describe_),
        std::static_pointer_cast<ServiceBase>(set_), std::static_pointer_cast<ServiceBase>(set_atomically_)})
    s->init();
}

msg::SetParametersResult ParameterServices::set(const std::vector<msg::Parameter>& parameters) {
  msg::SetParametersResult result;
  std::vector<ParameterChange> changes;
  std::set<std::string> names;
  for (const auto& p : parameters) {
    std::string why;
    const std::optional<ParameterValue> value = from_parameter_value_msg(p.value(), why);
    if (!value) {
      result.reason("parameter '" + p.name() + "' " + why);
      return result;
    }
    if (!names.insert(p.name()).second) {
      result.reason("parameter '" + p.name() + "' is given twice");
      return result;
    }
    ParameterStore::Checked checked = store_.check(p.name(), *value);
    if (!checked.value) {
      result.reason(checked.why);
      return result;
    }
    changes.push_back({p.name(), std::move(*checked.value)});
  }
  if (const std::string refused = callback_->call(changes); !refused.empty()) {
    result.reason(refused);
    return result;
  }
  for (const auto& c : changes) store_.assign(c.name, c.value, "set_parameters");
  result.successful(true);
  if (!changes.empty()) publish_event(changes, false);
  return result;
}

void ParameterServices::announce_declared() {
  std::vector<ParameterChange> all;
  for (const auto& [name, value] : store_.values()) all.push_back({name, value});
  publish_event(all, true);
}

void ParameterServices::publish_event(const std::vector<ParameterChange>& changed, bool as_new) {
  msg::ParameterEvent e;
  e.stamp(Time(node_clock::now_ns()).to_msg());
  e.node(node_fqn_);
  for (const auto& c : changed) {
    msg::Parameter p;
    p.name(c.name);
    p.value(to_parameter_value_msg(c.value));
    (as_new ? e.new_parameters() : e.changed_parameters()).push_back(p);
  }
  events_->publish(e);
}

}  // namespace alphanav::runtime
