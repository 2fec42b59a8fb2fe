#pragma once
// An activity: what the robot does while a place is marked. Its step() runs once per control
// cycle, commands at most a few motions through the Context and sets outcome variables for the
// guards. An activity declares the parameters a mission file may give it (its schema); the
// registry (activity_registry.hpp) checks a binding against the schema before building it.

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pfnav/supervisor/context.hpp"
#include "pfnav/supervisor/mission.hpp"

namespace pfnav::supervisor {

class Activity {
 public:
  virtual ~Activity() = default;
  // On entering its place (the outcome variables were just cleared).
  virtual void enter(Context&) {}
  virtual void step(Context& ctx) = 0;
};

// One parameter of an activity, as a mission file gives it (`parameters: {name: value}`) and
// `pfnav mission activities` lists it.
struct ParameterSpec {
  enum class Kind {
    kNumber,  // one number in [min, max]
    kWhole,   // one whole number in [min, max]
    kFlag,    // 0 or 1
    kList,    // one or more numbers, each in [min, max]
  };
  std::string name;
  Kind kind = Kind::kNumber;
  std::vector<double> fallback;  // the default: one number, or the default list
  double min = 0, max = 0;
  std::string unit;  // "cm", "°", "s", ... ("" for counts)
  std::string doc;   // one line

  // The four kinds, each in one line of a schema.
  static ParameterSpec number(std::string name, double fallback, double min, double max,
                              std::string unit, std::string doc) {
    return {std::move(name), Kind::kNumber, {fallback}, min, max, std::move(unit), std::move(doc)};
  }
  static ParameterSpec whole(std::string name, int fallback, int min, int max, std::string doc) {
    return {std::move(name), Kind::kWhole, {double(fallback)}, double(min),
            double(max),     "",           std::move(doc)};
  }
  static ParameterSpec flag(std::string name, bool fallback, std::string doc) {
    return {std::move(name), Kind::kFlag, {fallback ? 1.0 : 0.0}, 0, 1, "", std::move(doc)};
  }
  static ParameterSpec list(std::string name, std::vector<double> fallback, double min, double max,
                            std::string unit, std::string doc) {
    return {std::move(name), Kind::kList,   std::move(fallback), min, max,
            std::move(unit), std::move(doc)};
  }
};

struct ActivitySchema {
  std::string doc;  // one line: what the activity does
  std::vector<ParameterSpec> parameters;
};

// A binding's parameters, checked against the schema, with every default filled in.
class ActivityParameters {
 public:
  ActivityParameters(const ActivityBinding& binding, const std::string& file,
                     const ActivitySchema& schema);

  double number(std::string_view name) const;
  int whole(std::string_view name) const;
  bool flag(std::string_view name) const;
  const std::vector<double>& list(std::string_view name) const;

  const ActivityBinding& binding() const { return binding_; }
  const std::string& file() const { return file_; }

 private:
  const std::vector<double>& values(std::string_view name) const;

  const ActivityBinding& binding_;
  const std::string& file_;
  std::map<std::string, std::vector<double>, std::less<>> values_;
};

}  // namespace pfnav::supervisor
