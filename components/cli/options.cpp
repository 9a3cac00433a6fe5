#include "options.hpp"

#include <cmath>
#include <sstream>

namespace alphanav::cli {

Options::Options(const std::vector<std::string>& args, const std::set<std::string>& valued,
                 const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos && valued.count(a.substr(0, eq))) {
      values_[a.substr(0, eq)] = a.substr(eq + 1);  // --start=-1.5,0.5: values that begin with '-'
    } else if (valued.count(a)) {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      values_[a] = args[++i];
    } else if (flags.count(a)) {
      flags_.insert(a);
    } else {
      std::string known;
      for (const auto& v : valued) known += " " + v;
      for (const auto& f : flags) known += " " + f;
      throw UsageError("unknown option '" + a + "' (known:" + known + ")");
    }
  }
}

std::string Options::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string Options::require(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing required option " + name);
  return it->second;
}

std::optional<double> Options::written_number(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used == it->second.size()) return v;
  } catch (const std::exception&) {  // no number, or one beyond a double's range (1e999)
  }
  throw UsageError("option " + name + ": '" + it->second + "' is not a finite number");
}

double Options::number(const std::string& name, double fallback) const {
  const std::optional<double> v = written_number(name);
  if (!v) return fallback;
  if (!std::isfinite(*v)) throw UsageError("option " + name + ": '" + get(name, "") + "' is not a finite number");
  return *v;
}

double Options::number_in(const std::string& name, double fallback, double lo, double hi,
                          const std::string& unit) const {
  const double v = written_number(name).value_or(fallback);
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream why;
    why << name << " must be a finite number in [" << lo << ", " << hi << "]" << (unit.empty() ? "" : " ") << unit
        << " (got " << get(name, "") << ")";
    throw UsageError(why.str());
  }
  return v;
}

long long Options::integer(const std::string& name, long long fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  try {
    std::size_t used = 0;
    const long long v = std::stoll(it->second, &used);
    if (used != it->second.size()) throw std::invalid_argument(it->second);
    return v;
  } catch (const std::exception&) {
    throw UsageError("option " + name + ": '" + it->second + "' is not an integer");
  }
}

std::pair<double, double> Options::pair(const std::string& name) const {
  const std::string v = require(name);
  const auto comma = v.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument(v);
    std::size_t u1 = 0, u2 = 0;
    const std::string a = v.substr(0, comma), b = v.substr(comma + 1);
    const double x = std::stod(a, &u1), y = std::stod(b, &u2);
    if (u1 != a.size() || u2 != b.size() || !std::isfinite(x) || !std::isfinite(y)) throw std::invalid_argument(v);
    return {x, y};
  } catch (const std::exception&) {
    throw UsageError("option " + name + ": '" + v + "' is not X,Y (two finite numbers)");
  }
}

}  // namespace alphanav::cli
