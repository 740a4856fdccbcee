#include "aras/eval/options.hpp"

#include <string>
#include <vector>

#include "aras/cw/options.hpp"
#include "aras/runtime/files.hpp"

namespace aras::eval {

namespace {

using runtime::ConfigError;
using runtime::ConfigNode;

ArasFunction function_named(const ConfigNode& list, const std::string& name) {
  for (std::size_t i = 0; i < hmi::kFunctionCount; ++i) {
    if (name == hmi::to_string(static_cast<ArasFunction>(i))) return static_cast<ArasFunction>(i);
  }
  throw ConfigError(list.where("functions") + ": '" + name +
                    "' is not an ARAS function (curve_warning, speed_alert, "
                    "frontal_collision_warning, intersection_support, lane_change_support)");
}

}  // namespace

EvalOptions load_eval_options(const ConfigNode& config) {
  EvalOptions o;
  {
    // The curve warning's own file: its envelope and friction, validated by its own loader.
    const std::string file = runtime::beside(config.file(), config.text("curve_warning"));
    const ConfigNode cw_config = ConfigNode::load_file(file);
    const cw::CwOptions cw = cw::load_cw_options(cw_config, runtime::beside(file, "profiles"));
    o.rider = cw.rider;
    o.friction = cw.friction;
  }
  {
    const ConfigNode road =
        ConfigNode::load_file(runtime::beside(config.file(), config.text("road")));
    o.truth.curve_curvature = road.child("ahead").number("curve_curvature", 1e-5, 1.0);
  }

  const ConfigNode r = config.child("response");
  o.response.functions.clear();
  for (const std::string& name : r.texts("functions"))
    o.response.functions.push_back(function_named(r, name));
  if (o.response.functions.empty())
    throw ConfigError(r.where("functions") + ": name at least one function");
  o.response.before = r.number("before", 0.0, 60.0);
  o.response.after = r.number("after", 0.1, 60.0);
  o.response.step = r.number("step", 0.001, 1.0);
  o.response.response_from = r.number("response_from", 0.0, o.response.after);
  o.response.min_separation = r.number("min_separation", 0.0, 600.0);

  const ConfigNode t = config.child("truth");
  o.truth.envelope_limit = t.number("envelope_limit", 0.1, 10.0);
  o.truth.warn_window = t.number("warn_window", 0.0, 120.0);
  o.truth.comfortable_braking = t.number("comfortable_braking", 0.5, 10.0);
  o.truth.reaction_time = t.number("reaction_time", 0.0, 10.0);
  o.truth.max_lead = t.number("max_lead", o.truth.reaction_time + 0.1, 60.0);
  o.truth.false_alarm_use = t.number("false_alarm_use", 0.0, o.truth.envelope_limit);

  const ConfigNode f = config.child("figures");
  o.figures.onset = static_cast<int>(f.integer("onset", 1, 100000));
  o.figures.plans_before = f.number("plans_before", 0.0, 60.0);
  o.figures.plans_after = f.number("plans_after", 0.0, 60.0);
  o.figures.formats = f.texts("formats");
  for (const std::string& format : o.figures.formats) {
    if (format != "png" && format != "svg" && format != "pdf")
      throw ConfigError(f.where("formats") + ": '" + format + "' is not png, svg or pdf");
  }
  o.figures.python = f.text("python");
  return o;
}

}  // namespace aras::eval
