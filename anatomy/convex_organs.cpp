// The organs with a closed-form or one-root distance: sphere, capsule, ellipsoid. A convex organ's signed
// distance is a convex function of the point, so its smallest value along a segment is found by a
// golden-section search (the default toSegment).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "anatomy/organ_geometry.hpp"

namespace stylet {

namespace {

// Any unit vector perpendicular to v (v non-zero): where the gradient of a distance is not unique.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other =
      std::abs(v.x()) < 0.9 * v.norm() ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

// The distance from `point` to a ball of `radius` about `center`.
SignedDistance fromBall(const Eigen::Vector3d& point, const Eigen::Vector3d& center, double radius,
                        const Eigen::Vector3d& fallback_direction) {
  const Eigen::Vector3d away = point - center;
  const double norm = away.norm();
  SignedDistance d;
  d.distance_mm = norm - radius;
  d.gradient = norm > 0.0 ? Eigen::Vector3d(away / norm) : fallback_direction;
  return d;
}

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& point, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

class SphereOrgan final : public OrganGeometry {
 public:
  SphereOrgan(const Eigen::Vector3d& center, double radius) : center_(center), radius_(radius) {}
  SignedDistance toPoint(const Eigen::Vector3d& p) const override {
    return fromBall(p, center_, radius_, Eigen::Vector3d::UnitX());
  }
  double toSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override {
    return (closestOnSegment(center_, a, b) - center_).norm() - radius_;
  }
  BoundingBall boundingBall() const override { return {center_, radius_}; }

 private:
  Eigen::Vector3d center_;
  double radius_;
};

class CapsuleOrgan final : public OrganGeometry {
 public:
  CapsuleOrgan(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double radius)
      : start_(start), end_(end), radius_(radius) {}
  SignedDistance toPoint(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d axis = end_ - start_;
    return fromBall(p, closestOnSegment(p, start_, end_), radius_,
                    axis.squaredNorm() > 0.0 ? perpendicular(axis) : Eigen::Vector3d::UnitX());
  }
  BoundingBall boundingBall() const override {
    return {0.5 * (start_ + end_), 0.5 * (end_ - start_).norm() + radius_};
  }

 private:
  Eigen::Vector3d start_, end_;
  double radius_;
};

class EllipsoidOrgan final : public OrganGeometry {
 public:
  EllipsoidOrgan(const Eigen::Vector3d& center, const Eigen::Matrix3d& axes, const Eigen::Vector3d& radii)
      : center_(center), axes_(axes), radii_(radii) {}

  // The closest surface point x of y (organ frame) is x_i = e_i^2 y_i / (t + e_i^2) with t the root of
  // F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1 on (-e_min^2, inf), where F is convex and decreasing: Newton
  // from a point left of the root climbs to it without overshooting.
  SignedDistance toPoint(const Eigen::Vector3d& p) const override {
    Eigen::Vector3d y = axes_.transpose() * (p - center_);
    int smallest = 0;
    radii_.minCoeff(&smallest);
    const double e_min = radii_[smallest];
    // On the smallest axis' plane F has no pole; a nudge of 1e-10 e_min gives it one (and moves x by less).
    if (std::abs(y[smallest]) < 1e-10 * e_min) y[smallest] = std::copysign(1e-10 * e_min, y[smallest]);
    const Eigen::Vector3d e2 = radii_.cwiseProduct(radii_);
    const Eigen::Vector3d ey = radii_.cwiseProduct(y);
    const bool inside = (y.cwiseQuotient(radii_)).squaredNorm() < 1.0;
    // F >= 0 at both starts: the smallest axis' term alone is 1 at the first; F(0) > 0 outside.
    double t = -e2[smallest] + e_min * std::abs(y[smallest]);
    if (!inside) t = std::max(t, 0.0);
    for (int iteration = 0; iteration < 100; ++iteration) {
      double f = -1.0, df = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double q = ey[i] / (t + e2[i]);
        f += q * q;
        df -= 2.0 * q * q / (t + e2[i]);
      }
      if (!(f > 0.0) || !(df < 0.0)) break;
      const double step = -f / df;
      t += step;
      if (step <= 1e-15 * (std::abs(t) + e2[smallest])) break;
    }
    Eigen::Vector3d x;
    for (int i = 0; i < 3; ++i) x[i] = e2[i] * y[i] / (t + e2[i]);
    const Eigen::Vector3d offset = y - x;
    const double norm = offset.norm();
    SignedDistance d;
    d.distance_mm = inside ? -norm : norm;
    const Eigen::Vector3d normal = x.cwiseQuotient(e2).normalized();  // outward
    Eigen::Vector3d local =
        norm > 1e-12 * e_min ? Eigen::Vector3d((inside ? -1.0 : 1.0) / norm * offset) : normal;
    d.gradient = axes_ * local;
    return d;
  }
  BoundingBall boundingBall() const override { return {center_, radii_.maxCoeff()}; }

 private:
  Eigen::Vector3d center_;
  Eigen::Matrix3d axes_;
  Eigen::Vector3d radii_;
};

}  // namespace

double OrganGeometry::toSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  // Golden-section search of a convex function of s in [0, 1] to 1e-9 of the segment's length.
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  const auto at = [&](double s) { return toPoint(a + s * (b - a)).distance_mm; };
  double lo = 0.0, hi = 1.0;
  double s1 = hi - ratio * (hi - lo), s2 = lo + ratio * (hi - lo);
  double f1 = at(s1), f2 = at(s2);
  double best = std::min({at(0.0), at(1.0), f1, f2});
  while (hi - lo > 1e-9) {
    if (f1 < f2) {
      hi = s2, s2 = s1, f2 = f1;
      s1 = hi - ratio * (hi - lo);
      f1 = at(s1);
      best = std::min(best, f1);
    } else {
      lo = s1, s1 = s2, f1 = f2;
      s2 = lo + ratio * (hi - lo);
      f2 = at(s2);
      best = std::min(best, f2);
    }
  }
  return best;
}

std::unique_ptr<OrganGeometry> makeSphereOrgan(const Eigen::Vector3d& center_mm, double radius_mm) {
  if (!center_mm.allFinite() || !(radius_mm > 0.0) || !std::isfinite(radius_mm))
    throw std::invalid_argument("a sphere needs a finite centre and a radius > 0");
  return std::make_unique<SphereOrgan>(center_mm, radius_mm);
}

std::unique_ptr<OrganGeometry> makeCapsuleOrgan(const Eigen::Vector3d& start_mm,
                                                const Eigen::Vector3d& end_mm, double radius_mm) {
  if (!start_mm.allFinite() || !end_mm.allFinite() || !(radius_mm > 0.0) || !std::isfinite(radius_mm))
    throw std::invalid_argument("a capsule needs finite ends and a radius > 0");
  return std::make_unique<CapsuleOrgan>(start_mm, end_mm, radius_mm);
}

std::unique_ptr<OrganGeometry> makeEllipsoidOrgan(const Eigen::Vector3d& center_mm,
                                                  const Eigen::Matrix3d& axes,
                                                  const Eigen::Vector3d& radii_mm) {
  if (!center_mm.allFinite() || !radii_mm.allFinite() || !(radii_mm.minCoeff() > 0.0))
    throw std::invalid_argument("an ellipsoid needs a finite centre and radii > 0");
  if (!axes.allFinite() || !(axes.transpose() * axes).isIdentity(1e-9) || !(axes.determinant() > 0.0))
    throw std::invalid_argument("an ellipsoid's axes must be a rotation");
  return std::make_unique<EllipsoidOrgan>(center_mm, axes, radii_mm);
}

}  // namespace stylet
