// Typed errors of the runtime. Every message names what was wrong (file, node,
// key, topic, value) so that it can be shown to a user unchanged.
#pragma once

#include <stdexcept>
#include <string>

namespace alphanav::runtime {

/// Base of all runtime errors.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A node, namespace, topic or service name that breaks the ROS 2 naming rules.
class InvalidName : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// A parameter that is undeclared, of the wrong type, or out of range.
class ParameterError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// A params or launch file that cannot be read or parsed.
class ConfigError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// A DDS call that failed (entity creation, write, ...).
class DdsError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// No server matched a service client within the wait.
class ServiceUnavailable : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// A service call whose reply did not arrive in time.
class ServiceTimeout : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// A service call that ended because its node stopped.
class ServiceCancelled : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// A component type that is not registered.
class UnknownComponent : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

}  // namespace alphanav::runtime
