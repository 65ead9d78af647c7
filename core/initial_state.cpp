#include "core/initial_state.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "core/body_shapes.h"
#include "core/density_sph.h"
#include "core/holder_rod.h"

namespace gs {

int body_count(const SimulationSetup& setup) {
  return 1 + static_cast<int>(setup.more_bodies.size());
}

const BodySpec& body_at(const SimulationSetup& setup, int k) {
  return k == 0 ? setup.body : setup.more_bodies[k - 1].body;
}

const MaterialSpec& material_at(const SimulationSetup& setup, int k) {
  return k == 0 ? setup.material : setup.more_bodies[k - 1].material;
}

namespace {

bool same_material(const MaterialSpec& a, const MaterialSpec& b) {
  return a.density == b.density && a.vft_a == b.vft_a && a.vft_b == b.vft_b &&
         a.vft_t0 == b.vft_t0 && a.conductivity == b.conductivity &&
         a.heat_capacity == b.heat_capacity && a.surface_tension == b.surface_tension &&
         a.emissivity == b.emissivity;
}

}  // namespace

std::vector<MaterialSpec> setup_materials(const SimulationSetup& setup) {
  std::vector<MaterialSpec> out;
  for (int k = 0; k < body_count(setup); ++k) {
    const MaterialSpec& m = material_at(setup, k);
    bool known = false;
    for (const MaterialSpec& o : out) known = known || same_material(o, m);
    if (!known) out.push_back(m);
  }
  return out;
}

int material_index(const SimulationSetup& setup, int k) {
  const std::vector<MaterialSpec> all = setup_materials(setup);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (same_material(all[i], material_at(setup, k))) return static_cast<int>(i);
  return 0;
}

SimulationSetup material_setup(const SimulationSetup& setup, int m) {
  SimulationSetup one = setup;
  one.more_bodies.clear();
  one.material = setup_materials(setup)[m];
  bool first = true;
  for (int k = 0; k < body_count(setup); ++k) {
    if (material_index(setup, k) != m) continue;
    const double t = body_at(setup, k).temperature;
    one.body.temperature = first ? t : std::max(one.body.temperature, t);
    first = false;
  }
  return one;
}

long long particle_count(const SimulationSetup& setup) {
  long long n = 0;
  for (int k = 0; k < body_count(setup); ++k) n += body_particle_count(body_at(setup, k));
  return n;
}

BodyOverlap first_body_overlap(const SimulationSetup& setup) {
  const double s = setup.body.spacing;
  // Particles of the bodies so far, hashed by the lattice cell of side s they fall in.
  struct Cell {
    long long x, y, z;
    bool operator==(const Cell&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Cell& c) const {
      return std::hash<long long>()(c.x * 73856093LL ^ c.y * 19349663LL ^ c.z * 83492791LL);
    }
  };
  std::unordered_map<Cell, std::vector<std::pair<Vec3d, int>>, Hash> seen;
  auto cell_of = [s](const Vec3d& r) {
    return Cell{static_cast<long long>(std::floor(r.x / s)),
                static_cast<long long>(std::floor(r.y / s)),
                static_cast<long long>(std::floor(r.z / s))};
  };
  const double limit2 = s * s * (1 - 1e-6);
  BodyExtent seen_box;  // [m] the hashed particles' box
  for (int k = 0; k < body_count(setup); ++k) {
    const BodySpec& b = body_at(setup, k);
    const BodyLattice lattice = body_lattice(b);
    BodyOverlap found;
    const auto check = [&](const Vec3d& d, const std::array<int, 3>&) {
      if (found.first >= 0) return;
      const Vec3d r = b.center + d;
      const Cell c = cell_of(r);
      for (long long dz = -1; dz <= 1; ++dz)
        for (long long dy = -1; dy <= 1; ++dy)
          for (long long dx = -1; dx <= 1; ++dx) {
            auto it = seen.find(Cell{c.x + dx, c.y + dy, c.z + dz});
            if (it == seen.end() || found.first >= 0) continue;
            for (const auto& [q, other] : it->second) {
              const double d2 = length_squared(r - q);
              if (d2 >= limit2) continue;
              std::ostringstream m;
              m.precision(3);
              m << "bodies " << other << " and " << k << " overlap: a particle of body " << k
                << " at (" << r.x << ", " << r.y << ", " << r.z << ") m is " << std::sqrt(d2)
                << " m from one of body " << other << ", closer than the spacing " << s
                << " m (allowed: bodies at least one spacing apart)";
              found = {other, k, m.str()};
              return;
            }
          }
    };
    // Only a particle within a spacing of the hashed ones can be near one: the rest of a big body
    // is not visited.
    if (k > 0)
      for_each_body_point(b, body_indices_near(b, lattice, seen_box.lo, seen_box.hi), check);
    if (found.first >= 0) return found;
    // Only a particle within a spacing of a later body's box can be near one of its particles:
    // one big body hashes nothing.
    std::vector<BodyExtent> later;
    BodyExtent later_box;
    for (int j = k + 1; j < body_count(setup); ++j) {
      later.push_back(body_extent(body_at(setup, j)));
      later_box.add(later.back());
    }
    const auto near_later = [&](const Vec3d& r) {
      for (const BodyExtent& e : later)
        if (r.x > e.lo.x - s && r.x < e.hi.x + s && r.y > e.lo.y - s && r.y < e.hi.y + s &&
            r.z > e.lo.z - s && r.z < e.hi.z + s)
          return true;
      return false;
    };
    if (later.empty()) continue;
    const auto hash = [&](const Vec3d& d, const std::array<int, 3>&) {
      const Vec3d r = b.center + d;
      if (!near_later(r)) return;
      seen[cell_of(r)].push_back({r, k});
      seen_box.add(r, r);
    };
    for_each_body_point(b, body_indices_near(b, lattice, later_box.lo, later_box.hi), hash);
  }
  return {};
}

double rest_density(const SimulationSetup& setup) {
  const double s = setup.body.spacing;
  return lattice_rest_density(s, support_radius(setup), setup.material.density * s * s * s);
}

template <typename Real>
void fill_initial_state(const SimulationSetup& setup, const ParticleView<Real>& p) {
  int i = 0;
  for (int k = 0; k < body_count(setup); ++k) {
    const BodySpec& body = body_at(setup, k);
    const std::uint32_t material = material_bits(material_index(setup, k));
    const int lowest = lowest_layer(body);
    for_each_body_point(body, [&](const Vec3d& d, const std::array<int, 3>& l) {
      p.x[i] = static_cast<Real>(body.center.x + d.x);
      p.y[i] = static_cast<Real>(body.center.y + d.y);
      p.z[i] = static_cast<Real>(body.center.z + d.z);
      p.vx[i] = p.vy[i] = p.vz[i] = 0;
      if (p.temperature) p.temperature[i] = static_cast<Real>(body.temperature);
      p.flags[i] = (held_by_holder(body, d, l[2] - lowest) ? flag::kFixed : 0u) | material;
      p.id[i] = i;
      ++i;
    });
  }
}

template void fill_initial_state<float>(const SimulationSetup&, const ParticleView<float>&);
template void fill_initial_state<double>(const SimulationSetup&, const ParticleView<double>&);

}  // namespace gs
