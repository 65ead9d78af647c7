// The particles of a body (core/sim_spec.h BodySpec): the points of a cubic lattice of `spacing`
// inside its shape, centred on body.center. The lattice of a cube or box has particles_per_side
// (or round(side / spacing)) points per axis, symmetric about the centre; the other shapes take
// the points of a lattice with one point at the centre (a rod or tube along a coordinate axis:
// round(length / spacing) layers along it, symmetric about the centre) that lie inside the shape.
// A particle stands for a cube of spacing^3, so a body of volume V has about V / spacing^3
// particles. Host only.
#pragma once

#include <array>
#include <string>

#include "core/sim_spec.h"

namespace gs {

// The candidate lattice of a body: along axis a, the points (k - first[a]) * spacing from the
// centre for k = 0 .. count[a] - 1 (first[a] = (count[a] - 1) / 2).
struct BodyLattice {
  std::array<int, 3> count{};
  std::array<double, 3> first{};
};

BodyLattice body_lattice(const BodySpec& body);

// Whether the point `offset` [m] from the body's centre is inside its shape.
bool inside_shape(const BodySpec& body, const Vec3d& offset);

// The unit vector of a rod's or tube's axis (the axis must have a non-zero finite length).
Vec3d unit_axis(const BodySpec& body);

// fn(offset, k) for every particle of the body in lattice order (x fastest, z slowest):
// offset [m] from the centre, k its lattice indices.
template <typename Fn>
void for_each_body_point(const BodySpec& body, Fn&& fn) {
  const BodyLattice l = body_lattice(body);
  const bool all = body.shape == BodyShape::kCube || body.shape == BodyShape::kBox;
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy)
      for (int ix = 0; ix < l.count[0]; ++ix) {
        const Vec3d d{(ix - l.first[0]) * body.spacing, (iy - l.first[1]) * body.spacing,
                      (iz - l.first[2]) * body.spacing};
        if (all || inside_shape(body, d)) fn(d, std::array<int, 3>{ix, iy, iz});
      }
}

// The lowest lattice z index that holds a particle of the body (0 for a cube or box).
int lowest_layer(const BodySpec& body);

// [-] particles of the body, counted (a cube: particles_per_side^3).
long long body_particle_count(const BodySpec& body);

// [m^3] the shape's volume, from its dimensions (a cube: (particles_per_side spacing)^3).
double body_volume(const BodySpec& body);

// [m] lowest and highest particle position of the body, per axis.
struct BodyExtent {
  Vec3d lo, hi;
};
BodyExtent body_extent(const BodySpec& body);

// The first problem with a body's dimensions (<= 0, below one spacing, a tube wall not thinner
// than its radius, a zero axis, too few or too many particles) as {key, message}: key the
// BodySpec key it concerns ("radius", "axis", ...), which the message starts with; empty when
// there is none.
struct BodyProblem {
  std::string key, message;
};
BodyProblem body_dimension_problem(const BodySpec& body);

// [-] a body has at least this many particles: fewer is no continuum for a kernel of 2 spacings.
inline constexpr long long kMinBodyParticles = 8;

const char* shape_name(BodyShape shape);

}  // namespace gs
