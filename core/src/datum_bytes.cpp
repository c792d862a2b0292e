#include "datum_bytes.hpp"

#include <cstring>

#include "maic/errors.hpp"

namespace maic::bytes {

void Writer::u64(std::uint64_t v) {
  out_.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void Writer::f64(double v) {
  out_.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void Writer::str(const std::string& s) {
  u64(s.size());
  out_.append(s);
}
void Writer::strings(const std::vector<std::string>& v) {
  u64(v.size());
  for (const auto& s : v) str(s);
}

void Writer::datum(const Datum& d) {
  if (const auto* s = std::get_if<Scalar>(&d)) {
    u64(0);
    f64(s->value);
    str(s->unit);
    return;
  }
  const Table& t = std::get<Table>(d);
  u64(1);
  u64(t.meta.size());
  for (const auto& [k, v] : t.meta) {
    str(k);
    str(v);
  }
  u64(t.num_columns());
  for (const Column& c : t.columns()) {
    str(c.name());
    str(c.unit());
    u64(static_cast<std::uint64_t>(c.type()));
    std::visit(
        [&](const auto& vec) {
          using T = typename std::decay_t<decltype(vec)>::value_type;
          u64(vec.size());
          if constexpr (std::is_same_v<T, std::string>) {
            for (const auto& s : vec) str(s);
          } else {
            out_.append(reinterpret_cast<const char*>(vec.data()), vec.size() * sizeof(T));
          }
        },
        c.data());
  }
}

void Writer::datums(const h5::DatumMap& m) {
  u64(m.size());
  for (const auto& [k, d] : m) {
    str(k);
    datum(d);
  }
}

void Reader::take(void* p, std::size_t n) {
  if (n == 0) return;  // an empty column's data() may be null: memcpy(nullptr, ., 0) is UB
  if (n > data_.size() - at_) throw Error("truncated data");
  std::memcpy(p, data_.data() + at_, n);
  at_ += n;
}
std::uint64_t Reader::u64() {
  std::uint64_t v;
  take(&v, sizeof v);
  return v;
}
double Reader::f64() {
  double v;
  take(&v, sizeof v);
  return v;
}
std::string Reader::str() {
  const std::uint64_t n = u64();
  if (n > data_.size() - at_) throw Error("truncated data");
  std::string s = data_.substr(at_, n);
  at_ += n;
  return s;
}
std::vector<std::string> Reader::strings() {
  const std::uint64_t n = u64();
  if (n > (data_.size() - at_) / 8) throw Error("truncated data");
  std::vector<std::string> v(n);
  for (auto& s : v) s = str();
  return v;
}

Datum Reader::datum() {
  if (u64() == 0) {
    Scalar s;
    s.value = f64();
    s.unit = str();
    return s;
  }
  Table t;
  for (std::uint64_t k = 0, n = u64(); k < n; ++k) {
    std::string key = str();
    t.meta[key] = str();
  }
  for (std::uint64_t k = 0, n = u64(); k < n; ++k) {
    std::string name = str(), unit = str();
    const std::uint64_t type_code = u64();
    const std::uint64_t rows = u64();
    // Counts come from the data: check them before allocating (a damaged count must not ask
    // for terabytes). A string takes at least its 8-byte length, a number 8 bytes.
    if (type_code > 2) throw Error("bad column type in the data");
    if (rows > (data_.size() - at_) / 8) throw Error("truncated data");
    const auto type = static_cast<ColumnType>(type_code);
    if (type == ColumnType::String) {
      std::vector<std::string> v(rows);
      for (auto& s : v) s = str();
      t.add(Column(std::move(name), std::move(unit), std::move(v)));
    } else if (type == ColumnType::Int64) {
      std::vector<std::int64_t> v(rows);
      take(v.data(), rows * sizeof(std::int64_t));
      t.add(Column(std::move(name), std::move(unit), std::move(v)));
    } else {
      std::vector<double> v(rows);
      take(v.data(), rows * sizeof(double));
      t.add(Column(std::move(name), std::move(unit), std::move(v)));
    }
  }
  return t;
}

h5::DatumMap Reader::datums() {
  h5::DatumMap m;
  for (std::uint64_t k = 0, n = u64(); k < n; ++k) {
    std::string key = str();
    m.emplace(std::move(key), datum());
  }
  return m;
}

}  // namespace maic::bytes
