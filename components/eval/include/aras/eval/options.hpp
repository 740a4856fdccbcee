// Everything the evaluation is configured with, loaded from config/eval/eval.yaml (the rider
// envelope and friction from the curve warning's own configuration, what counts as a curve from
// the road's). Every field's unit and range is in its comment.
#pragma once

#include <string>
#include <vector>

#include "aras/cw/capability_envelope.hpp"
#include "aras/eval/ride.hpp"
#include "aras/runtime/config.hpp"

namespace aras::eval {

// Fig. 10: the rider's response around each warning onset.
struct ResponseOptions {
  std::vector<ArasFunction> functions{ArasFunction::kCurveWarning};  // whose onsets count [-]
  double before = 1.0;  // the window starts this long before the onset [s] >= 0
  double after = 5.0;   // and ends this long after it [s] > 0
  double step = 0.05;   // sampling of the window [s] > 0
  // The "mean after onset" the report compares between setups is taken from this long after
  // the onset to the window's end: the rider's reaction time is not the HMI's doing [s].
  double response_from = 0.5;
  // An onset less than this long after a counted one belongs to it: windows of one warning
  // that clears and rises again are not averaged twice [s] >= 0.
  double min_separation = 5.0;
};

// Warnings judged against the simulator's truth.
struct TruthOptions {
  double curve_curvature = 0.002;  // a curve is where |kappa| >= this (the road's) [1/m] > 0
  double envelope_limit = 1.0;     // a curve ridden above this envelope use is beyond it [-] > 0
  // A curve-warning onset up to this long before the curve's entry is about that curve [s].
  double warn_window = 10.0;
  // The last comfortable braking point brakes at this: about 0.3 g, what curve-speed and
  // collision warning practice takes for a driver's planned braking [m/s^2] > 0.
  double comfortable_braking = 3.0;
  // A warning is in time from this long before that point (the paper's Fig. 10 reaction) [s]
  double reaction_time = 1.0;
  double max_lead = 5.0;  // to at most this long before it; earlier is early [s] > reaction_time
  // A warning about a curve that asks for at most this of the envelope is false [-] < limit
  double false_alarm_use = 0.8;
};

// Figs. 6 and 7: around one curve-warning onset of the first log.
struct FigureOptions {
  int onset = 1;              // which onset, 1 = the first [-] >= 1
  double plans_before = 2.0;  // Fig. 7 draws the plans from this long before it [s] >= 0
  double plans_after = 1.5;   // to this long after it [s] >= 0
  std::vector<std::string> formats{"png", "svg"};  // files drawn per figure [-]
  std::string python = "/usr/bin/python3";         // Debian's, which has matplotlib [-]
};

struct EvalOptions {
  cw::RiderProfile rider;       // the capability envelope the curve warning plans with
  cw::FrictionLimits friction;  // the adherence it plans with
  ResponseOptions response;
  TruthOptions truth;
  FigureOptions figures;
};

// Throws runtime::ConfigError naming the key and file of a bad value.
EvalOptions load_eval_options(const runtime::ConfigNode& config);

}  // namespace aras::eval
