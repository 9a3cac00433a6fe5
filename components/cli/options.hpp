// `--key value` / `--flag` parsing for the subcommands, with errors that name
// the option and the bad value.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace alphanav::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Options {
 public:
  /// `valued`: options taking a value; `flags`: options without one.
  Options(const std::vector<std::string>& args, const std::set<std::string>& valued,
          const std::set<std::string>& flags);
  bool has(const std::string& name) const { return values_.count(name) != 0 || flags_.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback) const;
  std::string require(const std::string& name) const;
  /// A finite number; `fallback` when the option is not given.
  double number(const std::string& name, double fallback) const;
  /// The same within [lo, hi]; the error names the range and `unit` ("[m/s]").
  double number_in(const std::string& name, double fallback, double lo, double hi, const std::string& unit = "") const;
  long long integer(const std::string& name, long long fallback) const;
  /// "X,Y" → two numbers.
  std::pair<double, double> pair(const std::string& name) const;

 private:
  // The value as written (inf and NaN included); nullopt when not given.
  // Throws UsageError for text that is not a number.
  std::optional<double> written_number(const std::string& name) const;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace alphanav::cli
