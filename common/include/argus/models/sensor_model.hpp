#pragma once
// What every sensor model offers the visibility measures and pose searches.

#include "argus/core/types.hpp"
#include "argus/visibility/matrix_norm.hpp"

#include <memory>
#include <optional>

namespace argus {

// Where a sensor is and where its axis points. alpha is the pan angle of the axis in the
// world x-y plane (counter-clockwise from +x); beta its elevation above that plane
// (always 0 in a planar world).
struct SensorPose {
  Vec3 position = Vec3::Zero();
  double alpha = 0.0;
  double beta = 0.0;
};

// What a sensor looks at: the object's position and the unit normal of its marker surface
// (the camera model of seed 002 depends on the bearing from that normal; the proximity model
// ignores it).
struct Target {
  Target() = default;
  // Implicit on purpose: a bare point is a target whose marker faces +z.
  Target(const Vec3& where, const Vec3& facing = Vec3::UnitZ()) : position(where), normal(facing) {}

  Vec3 position = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

// Range, bearing and elevation of a target as the sensor of Fig. 2 (seed 000) sees it.
struct PolarGeometry {
  double range = 0.0;          // r, metres
  double bearing = 0.0;        // theta = azimuth - alpha, wrapped to (-pi, pi]
  double elevation = 0.0;      // phi = absolute elevation - beta
  double azimuth = 0.0;        // absolute azimuth of the line of sight
  double abs_elevation = 0.0;  // absolute elevation of the line of sight
};

PolarGeometry polar_geometry(const SensorPose& pose, const Vec3& target);

// The sensor head's frame in world coordinates, as columns: x along the axis (pan alpha,
// elevation beta), y to its left in the world x-y plane, z = x cross y (up when beta = 0).
// Readings in a sensor's own frame are expressed in it (docs/models.md, "Measurements").
Eigen::Matrix3d head_frame(double alpha, double beta);

class SensorModel {
 public:
  virtual ~SensorModel() = default;

  // World dimension the model measures in (2 or 3).
  virtual int dimension() const = 0;

  // Measurement covariance R in world Cartesian coordinates, or nothing when the target
  // is outside the field of view (infinite variance).
  virtual std::optional<Covariance> covariance(const SensorPose& pose, const Target& target) const = 0;

  // The a-priori accuracy of a reading of `target` taken from `pose`: the model's covariance
  // with the field-of-view cut lifted (the variance formulas where they are finite). A sensor
  // agent states it for the point it measured, which noise can carry just outside its view.
  virtual Covariance accuracy(const SensorPose& pose, const Target& target) const = 0;

  // Information matrix R^-1 (nothing outside the field of view); what fusion adds up.
  // Models override it with a form that needs no general matrix inverse.
  virtual std::optional<Covariance> information(const SensorPose& pose, const Target& target) const;

  // Single-sensor visibility 1/||R|| of an unoccluded target (seed 000 eq 1), 0 outside the
  // field of view. Models override it with a faster equivalent of the covariance path.
  virtual double visibility(const SensorPose& pose, const Target& target, MatrixNorm norm) const;

  // Lower bounds of the principal variances (one per eigenvalue of R) of any reading taken
  // from a distance in [min_range, max_range], whatever the sensor's orientation and the
  // target's normal. Searches prune with the ceilings they imply (visibility_ceiling,
  // information_trace_ceiling in matrix_norm.hpp), so a floor must never be above a variance
  // the model can produce. A zero entry means "no floor known": always sound, never prunes.
  virtual VecN variance_floor(double min_range, double max_range) const;
};

using SensorModelPtr = std::shared_ptr<const SensorModel>;

}  // namespace argus
