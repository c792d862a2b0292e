// The granular state of the bed in horizontal slabs, averaged over samples of a System: number
// density, solid fraction and granular temperature per species. Kinetic-theory estimates of the
// collision rate (coating.kinetic_time) read it. SI throughout.
#pragma once

#include <istream>
#include <ostream>
#include <vector>

#include "engine/system.hpp"

namespace maic::dem {

class GranularStateAverage {
 public:
  // `cells` equal slabs along z spanning the box.
  GranularStateAverage(const Params& p, int cells);

  // Adds the current state: per species and slab, the particle count and the sum of
  // |v - u|^2 with u the mean velocity of that species in that slab at this sample.
  void sample(const System& sys);

  struct Row {
    int species, cell;
    double z_low, z_high, volume;  // m, m, m^3
    double number_density;         // mean particles per volume [1/m^3]
    double solid_fraction;         // number_density * (4/3) pi r^3 of the species
    // sum |v - u|^2 / (3 sum (n - 1)) over the samples [m^2/s^2]: the granular temperature per
    // unit mass (one velocity component's variance about the local mean flow, unbiased: the
    // mean u is estimated from the same n particles). 0 for a slab that never held two.
    double granular_temperature;
  };
  std::vector<Row> rows() const;
  int samples() const { return samples_; }

  // The accumulated sums, for a checkpoint of a long run (binary, engine/binary_io.hpp); load
  // needs an object built from the same Params and cells.
  void save(std::ostream& os) const;
  void load(std::istream& is);

 private:
  std::vector<double> radius_;
  double z0_, dz_, area_;
  int cells_, samples_ = 0;
  // [species * cells + cell]: particles, sum of |v - u|^2, and its degrees of freedom n - 1 per
  // slab and sample (u is the slab's own mean, which takes one of the n)
  std::vector<double> count_, fluct_, dof_;
};

}  // namespace maic::dem
