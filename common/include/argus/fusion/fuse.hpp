#pragma once
// Fusing the measurements of a demand instant into one estimate of the object's pose:
// inverse-covariance (information) fusion, naish2001a eq 6a, and the fault-tolerant
// Optimal-Region fusion of bakhtari2008 eqs 16-19 applied axis by axis. Estimation errors of
// eqs 20-21.

#include "argus/fusion/measurement.hpp"
#include "argus/fusion/optimal_region.hpp"
#include "argus/models/sensor_model.hpp"
#include "argus/tracker/kalman.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace argus {

enum class FusionMethod { kInformation, kOptimalRegion };
std::string to_string(FusionMethod method);

struct FusionOptions {
  FusionMethod method = FusionMethod::kOptimalRegion;  // the estimate a system reports first
  // delta of eq 16 as a multiple of the standard deviation the sensor states for the axis.
  double interval_sigmas = 3.0;
  // Information fusion adds the tracker's prediction of the instant as a prior (`prior:
  // tracker`, ours) or fuses the measurements alone (`prior: none`, naish2001a eq 6a).
  bool tracker_prior = true;
  // Information fusion reads a planar proximity measurement as the range and bearing it was
  // taken as (`measurements: range-bearing`, ours) or as its Cartesian point and covariance
  // (`measurements: cartesian`, naish2001a eq 5-6a).
  bool range_bearing = true;
};

struct Estimate {
  FusionMethod method = FusionMethod::kInformation;
  Vec3 position = Vec3::Zero();
  std::optional<Vec3> normal;       // when the measurements carry normals
  bool guaranteed = true;           // Optimal Region: every axis found n - n_f intervals meeting
  std::vector<size_t> inconsistent; // sensors whose interval missed the region on some axis
};

// x = (sum R_i^-1)^-1 sum R_i^-1 z_i; the normal as the inverse-variance weighted mean
// direction. With a `prior` (the tracker's predicted distribution of the point), its
// information P0^-1 and P0^-1 x0 are added to both sums: two proximity sensors whose lines of
// sight are nearly parallel leave the sum nearly singular across them, and the prior is what
// the fusion already knew there. Throws ArgusError for no measurement, and for a prior of
// another dimension or whose covariance is not positive definite.
Estimate information_fusion(std::span<const Measurement> measurements, int dimension,
                            const std::optional<PointPrediction>& prior = std::nullopt);

// The position given the measurements and the prior, reading each measurement that has a
// sighting by its own likelihood: range ~ N(rho(x), sigma_r^2(rho(x))) and bearing ~
// N(beta(x), sigma_theta^2(beta(x))), the variances being `models[i]`'s polar_variances (the
// measurement's sensor's model), where rho and beta are the range and the bearing off the axis
// at which the sensor would see a point x, and a sighting is impossible from beyond the field
// of view. Measurements without one (cameras) enter as Gaussians of their Cartesian point and
// covariance. Planar only. Why: a bearing error of tenths of a radian, common off the axis,
// puts the Cartesian point centimetres short of the object along a line of sight its
// covariance says is precise to millimetres (docs/models.md, "Fusion"). With a prior, the
// posterior's mean, integrated on grids fine enough for the likelihood's peaks on the sensors'
// axes (its mode sits on one such peak, often centimetres off the posterior's mass); without
// one, the likelihood's mode, by Nelder-Mead from information_fusion's estimate.
// Throws ArgusError for no measurement or `models` of another size than `measurements`.
Estimate range_bearing_fusion(std::span<const Measurement> measurements, std::span<const SensorModel* const> models,
                              const std::optional<PointPrediction>& prior);

// The point of the box [lo, hi] (the scenario's workspace) nearest `estimate`'s position, in
// the first `dimension` coordinates: an object is never outside the workspace.
void keep_in_workspace(Estimate& estimate, const Vec3& lo, const Vec3& hi, int dimension);

// What the measurements alone say of the point at `time`: their information fusion without a
// prior, x = (sum R_i^-1)^-1 sum R_i^-1 z_i, with its covariance (sum R_i^-1)^-1, for the tracker
// to take in (tracker.feedback: fused). Nothing when no measurement has a position or their
// information is singular (lines of sight that leave a direction unmeasured).
std::optional<PointPrediction> measured_fix(std::span<const Measurement> measurements, int dimension, double time);

// A planar polar reading (m.sighting, read by `model`) as a position measurement for a Kalman
// filter whose prediction is `predicted`: the extended Kalman filter's linearisation at the
// prediction, written as a point and a covariance. The range error goes along the predicted line
// of sight, the bearing error across it at the predicted range; the range's variance is the
// model's there, the bearing's the model's expected over the prediction's spread across the line
// of sight (three points, exact for a variance quadratic in the bearing), at most pi^2. Why at
// the prediction: read at the measured point, a bearing that is tenths of a radian off would
// put the range along the wrong line (docs/models.md, "Sensors that track"). Nothing without a
// sighting, at a predicted range of zero, or where the model could not see the prediction.
std::optional<PointPrediction> sighting_as_position(const Measurement& m, const SensorModel& model,
                                                    const PointPrediction& predicted);

// Per axis (x, y[, z], and each normal component), intervals z_i +- interval_sigmas sigma_i,
// fused with the largest n_f < n/2. Throws ArgusError for no measurement.
Estimate optimal_region_fusion(std::span<const Measurement> measurements, int dimension, double interval_sigmas);

struct EstimationError {
  double position = 0.0;                  // e_position, eq 20, m
  std::optional<double> orientation;      // e_orientation, eq 21, rad (when normals are estimated)
};

EstimationError estimation_error(const Estimate& estimate, const Target& truth, int dimension);

}  // namespace argus
