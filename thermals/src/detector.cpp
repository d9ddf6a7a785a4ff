#include "soarsim/thermals/detector.hpp"

namespace soarsim::thermals {

void ThermalDetector::clear_candidate() {
  origin_.reset();
  gain_m_ = 0.0;
  final_m_ = 0.0;
  climb_open_ = false;
}

Pass ThermalDetector::pass_until(double t_s, std::size_t climb_end) const {
  Pass pass;
  pass.detected_s = t_s;
  pass.origin_altitude_m = *origin_;
  pass.gain_m = gain_m_;
  pass.final_altitude_m = final_m_;
  pass.samples.assign(window_.begin(), window_.end());
  pass.climb_begin = climb_begin_;
  pass.climb_end = climb_end;
  return pass;
}

void ThermalDetector::reset() {
  clear_candidate();
  previous_.reset();
  window_.clear();
}

std::optional<Pass> ThermalDetector::step(const AltitudeSample& sample) {
  if (!previous_) {
    previous_ = sample;
    window_.push_back({sample.t_s, sample.position_m, 0.0});
    return std::nullopt;
  }
  const double h = sample.position_m.z();
  const double dh = h - previous_->position_m.z();
  const double dt = sample.t_s - previous_->t_s;
  window_.push_back({sample.t_s, sample.position_m, dt > 0.0 ? dh / dt : 0.0});
  previous_ = sample;

  // Algorithm 1, line by line (an unset origin is the pseudocode's 0).
  std::optional<Pass> detected;
  if (dh > 0.0) {                                   // line 4
    if (!origin_) {                                 // line 5
      origin_ = h;                                  // line 6: origin of a potential thermal
      climb_begin_ = window_.size() - 1;
      climb_open_ = true;
    } else {                                        // line 8: gain and maximum altitude
      if (!climb_open_) {
        climb_begin_ = window_.size() - 1;
        climb_open_ = true;
      }
      gain_m_ = h - *origin_;
      final_m_ = std::max(final_m_, h);
      const std::optional<double>& sustained_s = params_.sustained_climb_s;
      if (sustained_s && gain_m_ > params_.h_threshold_m &&
          sample.t_s - window_[climb_begin_].t_s >= *sustained_s) {
        detected = pass_until(sample.t_s, window_.size());  // a climb still going on:
        origin_ = h;                                       // the rest is a climb of its own
        gain_m_ = 0.0;
        final_m_ = h;
        climb_begin_ = window_.size() - 1;
      }
    }
  } else if ((origin_ && h < *origin_) || h < final_m_) {  // line 11: a descent after a climb
    if (gain_m_ > params_.h_threshold_m) {          // line 12
      // line 13: thermal detected; this first descending sample ends the climb
      detected = pass_until(sample.t_s, window_.size() - 1);
    }
    clear_candidate();                              // lines 14, 16
  } else {
    origin_ = h;                                    // line 19: the origin follows
    climb_open_ = false;
  }

  // Keep the context window: everything since the climb began, and context_s before.
  const double keep_from =
      (climb_open_ ? window_[climb_begin_].t_s : sample.t_s) - params_.context_s;
  while (window_.size() > 1 && window_.front().t_s < keep_from) {
    window_.pop_front();
    if (climb_begin_ > 0) --climb_begin_;
  }
  return detected;
}

}  // namespace soarsim::thermals
