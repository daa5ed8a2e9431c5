// F/T pre-processing (§2.2, "the external part"): the wrench that contacts exert on the sub-chain
// beyond a sensor, w_ext = w_model(q, v, a) - (w_raw - offset), at the sensor, in its frame.
// w_model is what the sensor would read with no contact: the sub-chain's weight and inertia, by
// RNEA (3.1)-(3.2). The offset comes from a tare: samples with no contact.
#pragma once
#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::estimation {

class FtCompensator {
 public:
  FtCompensator(const model::Model& m, int sensor_frame) : m_(m), sensor_(sensor_frame) { model::require_transmitted_wrench(m, sensor_frame); }

  // The sensor's no-contact wrench; runs rnea on d (no allocation).
  Vector6 model_wrench(model::Data& d, model::ConstRefVector q, model::ConstRefVector v, model::ConstRefVector a) const {
    model::rnea(m_, d, q, v, a);
    return model::frame_transmitted_wrench(m_, d, sensor_);
  }
  // Tare: average raw - model over samples with no contact.
  void add_tare_sample(const Vector6& raw, const Vector6& model) {
    sum_ += raw - model;
    ++n_;
  }
  void finish_tare() {
    if (n_ > 0) offset_ = sum_ / n_;
    sum_.setZero();
    n_ = 0;
  }
  void set_offset(const Vector6& o) { offset_ = o; }
  const Vector6& offset() const { return offset_; }
  Vector6 external(const Vector6& raw, const Vector6& model) const { return model - (raw - offset_); }
  int sensor_frame() const { return sensor_; }

 private:
  const model::Model& m_;
  int sensor_;
  Vector6 offset_ = Vector6::Zero(), sum_ = Vector6::Zero();
  int n_ = 0;
};

}  // namespace skinwbc::estimation
