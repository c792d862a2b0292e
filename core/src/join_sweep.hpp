// The instances of a swept node joined into one table per output port, each table with one
// column per swept parameter (docs/writing-workflows.md, "Sweeps").
#pragma once

#include <vector>

#include "hdf5_store.hpp"
#include "resolve.hpp"

namespace maic {

// Instance 0's rows first; a swept scalar output becomes a table of one column named after the
// port. A column the component already reports under a swept name, echoing the swept value, is
// not added again; one that means something else keeps its name and the swept value goes into
// "sweep.<name>". Throws when the instances' tables cannot be stacked (other columns).
h5::DatumMap join_sweep(const PlanNode& node, const std::vector<h5::DatumMap>& parts);

}  // namespace maic
