// The data of a results.h5 for maic.Results, read with the core's reader (the one of
// `maic show`), so that Python does not know the file's layout: tables as their columns (numbers
// as numpy arrays, text as lists of str) with units and metadata, scalars with their unit, and
// /provenance as its attributes, workflow text and tables.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <map>
#include <string>

#include "hdf5_store.hpp"

namespace maic::python {

class ResultsFile {
 public:
  explicit ResultsFile(const std::string& file);  // maic.Error when unreadable or damaged

  const std::string& path() const { return path_; }
  pybind11::list nodes() const;
  // [(port, "table" | "scalar")] of one node, in port order.
  pybind11::list ports(const std::string& node) const;
  // {"columns": [(name, unit, values)], "meta": {key: text}, "rows": n}
  pybind11::dict table(const std::string& node, const std::string& port) const;
  // (value, unit)
  pybind11::tuple scalar(const std::string& node, const std::string& port) const;
  // {"attrs": {...}, "workflow": text, "tables": {name: [(column, unit, values)]}}
  pybind11::dict provenance() const;

 private:
  const Datum& datum(const std::string& node, const std::string& port) const;
  std::string path_;
  std::map<std::string, h5::DatumMap> nodes_;
};

// Binds ResultsFile as maic._maic.ResultsFile.
void bind_results(pybind11::module_& m);

}  // namespace maic::python
