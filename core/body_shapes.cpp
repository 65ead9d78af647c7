#include "core/body_shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/initial_state.h"

namespace gs {
namespace {

double component(const Vec3d& v, int a) {
  return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

bool cylinder(BodyShape s) {
  return s == BodyShape::kRod || s == BodyShape::kTube;
}

// Points along an axis: n symmetric about the centre.
void symmetric(BodyLattice& l, int a, int n) {
  l.count[a] = std::max(n, 1);
  l.first[a] = 0.5 * (l.count[a] - 1);
}

// [m] half the shape's extent along axis a.
double half_extent(const BodySpec& b, int a) {
  switch (b.shape) {
    case BodyShape::kCube:
      return 0.5 * b.particles_per_side * b.spacing;
    case BodyShape::kBox:
      return 0.5 * component(b.size, a);
    case BodyShape::kSphere:
      return b.radius;
    case BodyShape::kEllipsoid:
      return component(b.radii, a);
    case BodyShape::kRod:
    case BodyShape::kTube: {
      const double u = std::abs(component(unit_axis(b), a));
      return u * 0.5 * b.length + b.radius * std::sqrt(std::max(0.0, 1 - u * u));
    }
  }
  return 0;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

const char* shape_name(BodyShape shape) {
  switch (shape) {
    case BodyShape::kCube:
      return "cube";
    case BodyShape::kBox:
      return "box";
    case BodyShape::kSphere:
      return "sphere";
    case BodyShape::kEllipsoid:
      return "ellipsoid";
    case BodyShape::kRod:
      return "rod";
    case BodyShape::kTube:
      return "tube";
  }
  return "?";
}

Vec3d unit_axis(const BodySpec& b) {
  const double len = length(b.axis);
  return b.axis * (1.0 / len);
}

BodyLattice body_lattice(const BodySpec& b) {
  BodyLattice l;
  for (int a = 0; a < 3; ++a) {
    if (b.shape == BodyShape::kCube) {
      symmetric(l, a, b.particles_per_side);
    } else if (b.shape == BodyShape::kBox) {
      symmetric(l, a, static_cast<int>(std::lround(component(b.size, a) / b.spacing)));
    } else if (cylinder(b.shape) && std::abs(component(unit_axis(b), a)) == 1.0) {
      symmetric(l, a, static_cast<int>(std::lround(b.length / b.spacing)));
    } else {
      const int m = static_cast<int>(std::floor(half_extent(b, a) / b.spacing * (1 + kBodySlack)));
      symmetric(l, a, 2 * m + 1);
    }
  }
  return l;
}

bool inside_shape(const BodySpec& b, const Vec3d& d) {
  const double slack = 1 + kBodySlack;
  switch (b.shape) {
    case BodyShape::kCube:
    case BodyShape::kBox:
      return true;
    case BodyShape::kSphere:
      return length_squared(d) <= b.radius * b.radius * slack;
    case BodyShape::kEllipsoid: {
      const Vec3d q{d.x / b.radii.x, d.y / b.radii.y, d.z / b.radii.z};
      return length_squared(q) <= slack;
    }
    case BodyShape::kRod:
    case BodyShape::kTube: {
      const Vec3d a = unit_axis(b);
      const double t = dot(d, a);
      if (std::abs(t) > 0.5 * b.length * slack) return false;
      const double r2 = length_squared(d - a * t);
      if (r2 > b.radius * b.radius * slack) return false;
      const double inner = b.radius - b.wall;
      // The inner surface is open, the outer closed: a wall of w / s lattice radii, not one more.
      return b.shape == BodyShape::kRod || r2 > inner * inner * slack;
    }
  }
  return false;
}

double body_volume(const BodySpec& b) {
  const double pi = std::numbers::pi;
  switch (b.shape) {
    case BodyShape::kCube:
      return std::pow(b.particles_per_side * b.spacing, 3);
    case BodyShape::kBox:
      return b.size.x * b.size.y * b.size.z;
    case BodyShape::kSphere:
      return 4.0 / 3.0 * pi * b.radius * b.radius * b.radius;
    case BodyShape::kEllipsoid:
      return 4.0 / 3.0 * pi * b.radii.x * b.radii.y * b.radii.z;
    case BodyShape::kRod:
      return pi * b.radius * b.radius * b.length;
    case BodyShape::kTube: {
      const double inner = b.radius - b.wall;
      return pi * (b.radius * b.radius - inner * inner) * b.length;
    }
  }
  return 0;
}

BodyProblem body_dimension_problem(const BodySpec& b) {
  const double s = b.spacing;
  auto at_least_spacing = [&](const std::string& key, double v) -> BodyProblem {
    if (v >= s) return {};
    return {key, key + " = " + num(v) + " m is below one spacing " + num(s) +
                     " m (allowed: at least body.spacing)"};
  };
  BodyProblem p;
  switch (b.shape) {
    case BodyShape::kCube:
      break;
    case BodyShape::kBox:
      for (int a = 0; a < 3 && p.key.empty(); ++a)
        p = at_least_spacing("size", component(b.size, a));
      break;
    case BodyShape::kSphere:
      p = at_least_spacing("radius", b.radius);
      break;
    case BodyShape::kEllipsoid:
      for (int a = 0; a < 3 && p.key.empty(); ++a)
        p = at_least_spacing("radii", component(b.radii, a));
      break;
    case BodyShape::kRod:
    case BodyShape::kTube: {
      const double axis = length(b.axis);
      if (!(axis > 0) || !std::isfinite(axis))
        return {"axis", "axis = [" + num(b.axis.x) + ", " + num(b.axis.y) + ", " + num(b.axis.z) +
                            "] has no direction (allowed: a vector of non-zero finite length)"};
      p = at_least_spacing("radius", b.radius);
      if (p.key.empty()) p = at_least_spacing("length", b.length);
      if (p.key.empty() && b.shape == BodyShape::kTube) {
        p = at_least_spacing("wall", b.wall);
        if (p.key.empty() && !(b.wall < b.radius))
          p = {"wall", "wall = " + num(b.wall) + " m is not thinner than the radius " +
                           num(b.radius) + " m (allowed: wall < radius; a solid one is a rod)"};
      }
      break;
    }
  }
  if (!p.key.empty()) return p;
  const BodyLattice l = body_lattice(b);
  const double candidates = double(l.count[0]) * l.count[1] * l.count[2];
  if (candidates > double(kMaxParticles))
    return {"spacing", "spacing: the " + std::string(shape_name(b.shape)) + " would have about " +
                           num(body_volume(b) / (s * s * s)) + " particles (allowed: at most " +
                           std::to_string(kMaxParticles) + ")"};
  const long long n = body_particle_count(b);
  if (n < kMinBodyParticles)
    return {"spacing", "spacing: the " + std::string(shape_name(b.shape)) + " holds " +
                           std::to_string(n) + " particles at spacing " + num(s) +
                           " m (allowed: at least " + std::to_string(kMinBodyParticles) + ")"};
  return {};
}

}  // namespace gs
