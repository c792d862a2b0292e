// The `collisions` schema: one row per contact, from first touch to separation. Written by the
// DEM plugin (or read from another code's log with io.read_csv), read by the impact and coating
// plugins. It lives here, outside every plugin, so that none depends on another. Its columns are
// declared once with the row that fills them (maic/table_rows.hpp): a writer adds its own after
// them.
#pragma once

#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/table.hpp"
#include "maic/table_rows.hpp"

namespace maic::schemas {

// One contact (SI).
struct Collision {
  std::string pair;
  double t_start = 0, duration = 0, normal_velocity = 0, max_normal_force = 0, max_overlap = 0,
         max_tangential_force = 0;
};

inline const TableRows<Collision>& collision_rows() {
  static const TableRows<Collision> rows =
      TableRows<Collision>()
          .add("pair", "1", "species pair, e.g. host-host, magnet-host, host-wall",
               &Collision::pair)
          .add("t_start", "s", "time of first touch", &Collision::t_start)
          .add("duration", "s", "time from first touch to separation", &Collision::duration)
          .add("normal_velocity", "m/s", "normal relative speed at impact",
               &Collision::normal_velocity)
          .add("max_normal_force", "N", "peak normal contact force", &Collision::max_normal_force)
          .add("max_overlap", "m", "peak normal overlap", &Collision::max_overlap)
          .add("max_tangential_force", "N", "peak tangential contact force",
               &Collision::max_tangential_force);
  return rows;
}

inline Schema collisions() {
  return collision_rows().schema("collisions",
                                 "one row per contact from first touch to separation");
}

// The two bodies of a contact: columns a log may add (dem.device does), from which Hertz impact
// rebuilds the peak force (force_from: hertz_impact in impact.guest_host and
// coating.contact_area_time).
struct CollisionBodies {
  double reduced_mass = 0, effective_radius = 0;
};

inline const TableRows<CollisionBodies>& collision_body_rows() {
  static const TableRows<CollisionBodies> rows =
      TableRows<CollisionBodies>()
          .add("reduced_mass", "kg", "m* = m1 m2/(m1 + m2) (a wall: the particle's mass)",
               &CollisionBodies::reduced_mass)
          .add("effective_radius", "m", "R* = R1 R2/(R1 + R2) (a wall: the particle's radius)",
               &CollisionBodies::effective_radius);
  return rows;
}

// The columns Hertz impact reads from a collisions table.
struct HertzImpactColumns {
  const std::vector<std::string>& pair;
  const std::vector<double>& normal_velocity;
  const std::vector<double>& reduced_mass;
  const std::vector<double>& effective_radius;
};

// Throws maic::Error naming the input, the first column missing (or not float64) and what to do.
inline HertzImpactColumns hertz_impact_columns(const Table& t) {
  auto need = [&t](const char* name, const char* unit) -> const std::vector<double>& {
    if (!t.has(name) || t.column(name).type() != ColumnType::Float64)
      throw Error(std::string("input 'collisions': force_from: hertz_impact needs the column ") +
                  name + " (float64, " + unit + "; dem.device writes it), or set force_from: dem");
    return t.f64(name);
  };
  return {t.str("pair"), need("normal_velocity", "m/s"), need("reduced_mass", "kg"),
          need("effective_radius", "m")};
}

}  // namespace maic::schemas
