#include "sampling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include "maic/suggest.hpp"
#include "resolve.hpp"

namespace maic {

namespace {

// u in (0, 1) from 53 random bits, never 0 or 1 (the inverse CDFs are infinite there). By hand,
// not std::uniform_real_distribution, whose output the standard leaves to the library.
double unit(std::mt19937_64& g) {
  return (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
}

double normal_quantile(double u) {
  return std::sqrt(2.0) * boost::math::erf_inv(2.0 * u - 1.0);
}
double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

// One parameter's distribution: u in (0, 1) -> a value of the parameter.
using Quantile = std::function<Value(double)>;

struct Parsed {
  bool ok = true;
  Quantile q;
  bool bounded = true;  // finite at u = 0 and 1 (the Morris design's end levels)
};

double real_of(const ParamSpec& spec, const Value& v, Diagnostics& diag, bool& ok) {
  try {
    return resolve_param(spec, v).as_real();
  } catch (const InputError& e) {
    diag.errors.push_back(e);
    ok = false;
    return 0.0;
  }
}

// sd-like quantities: the parameter's dimension, > 0, no range.
double spread_of(const Value& v, Dimension d, const std::string& what, Diagnostics& diag,
                 bool& ok) {
  try {
    const double x = v.as_si(d);
    if (x > 0 && std::isfinite(x)) return x;
    diag.error(v.where(), fmt::format("{}: must be > 0, got {}", what, v.brief()));
  } catch (const InputError& e) {
    diag.errors.push_back(InputError(e.where, what + ": " + e.message));
  }
  ok = false;
  return 0.0;
}

const Value* need(const Value& m, const char* key, const std::string& at, Diagnostics& diag) {
  const Value* v = m.is_map() ? m.find(key) : nullptr;
  if (!v) diag.error(m.where(), fmt::format("{}: needs '{}'", at, key));
  return v;
}

// [low, high] of a truncation or a uniform, checked low < high.
bool pair_of(const Value& v, const ParamSpec& spec, const std::string& at, Diagnostics& diag,
             double& lo, double& hi) {
  if (!v.is_list() || v.as_list().size() != 2) {
    diag.error(v.where(), fmt::format("{}: expected [low, high], got {}", at, v.brief()));
    return false;
  }
  bool ok = true;
  lo = real_of(spec, v.as_list()[0], diag, ok);
  hi = real_of(spec, v.as_list()[1], diag, ok);
  if (ok && !(lo < hi)) {
    diag.error(v.where(), fmt::format("{}: low must be below high", at));
    return false;
  }
  return ok;
}

Value real_value(double x) {
  return Value(x);
}

Parsed normal_like(const Value& body, const ParamSpec& spec, const std::string& at, bool log,
                   Diagnostics& diag) {
  Parsed p;
  const Value* centre = need(body, log ? "median" : "mean", at, diag);
  const Value* spread = need(body, log ? "gsd" : "sd", at, diag);
  if (!centre || !spread) return {false, {}};
  const double c = real_of(spec, *centre, diag, p.ok);
  const double s = log ? spread_of(*spread, dim::none, at + ".gsd", diag, p.ok)
                       : spread_of(*spread, spec.dimension, at + ".sd", diag, p.ok);
  if (log && p.ok && !(s > 1.0)) {
    diag.error(spread->where(), at + ".gsd: the geometric standard deviation must exceed 1");
    p.ok = false;
  }
  if (log && p.ok && !(c > 0.0)) {
    diag.error(centre->where(), at + ".median: must be > 0 for a lognormal");
    p.ok = false;
  }
  double a = -INFINITY, b = INFINITY;
  if (const Value* t = body.find("truncate"))
    p.ok = pair_of(*t, spec, at + ".truncate", diag, a, b) && p.ok;
  for (const auto& [k, v] : body.as_map())
    if (k != "mean" && k != "sd" && k != "median" && k != "gsd" && k != "truncate")
      diag.error(v.key_where(), fmt::format("{}: unknown key '{}'", at, k)), p.ok = false;
  if (!p.ok) return p;
  // standardised truncation: z in [za, zb]
  const double mu = log ? std::log(c) : c, sigma = log ? std::log(s) : s;
  auto z_of = [&](double x) {
    return log ? (x > 0 ? (std::log(x) - mu) / sigma : -INFINITY) : (x - mu) / sigma;
  };
  const double fa = normal_cdf(z_of(a)), fb = normal_cdf(z_of(b));
  if (!(fb > fa)) {
    diag.error(body.where(), at + ": the truncation holds no probability");
    return {false, {}};
  }
  p.bounded = std::isfinite(a) && std::isfinite(b);
  p.q = [=](double u) {
    const double z = normal_quantile(fa + u * (fb - fa));
    const double x = mu + sigma * z;
    return real_value(std::clamp(log ? std::exp(x) : x, a, b));
  };
  return p;
}

Parsed choice(const Value& body, const ParamSpec& spec, const std::string& at, Diagnostics& diag) {
  const Value* list = &body;
  const Value* weights = nullptr;
  if (body.is_map()) {
    list = need(body, "values", at, diag);
    weights = body.find("weights");
    if (!list) return {false, {}};
  }
  if (!list->is_list() || list->as_list().empty()) {
    diag.error(list->where(), at + ": expected a non-empty list of values");
    return {false, {}};
  }
  std::vector<Value> values;
  for (const Value& v : list->as_list()) {
    try {
      values.push_back(resolve_param(spec, v));
    } catch (const InputError& e) {
      diag.errors.push_back(e);
      return {false, {}};
    }
  }
  std::vector<double> w(values.size(), 1.0);
  if (weights) {
    if (!weights->is_list() || weights->as_list().size() != values.size()) {
      diag.error(weights->where(), at + ".weights: one weight per value");
      return {false, {}};
    }
    for (std::size_t k = 0; k < w.size(); ++k) {
      const Value& x = weights->as_list()[k];
      w[k] = x.is_number() ? x.as_real() : -1.0;
      if (!(w[k] >= 0) || !std::isfinite(w[k])) {
        diag.error(x.where(), at + ".weights: each weight must be a number >= 0");
        return {false, {}};
      }
    }
  }
  std::vector<double> cum(w.size());
  std::partial_sum(w.begin(), w.end(), cum.begin());
  if (!(cum.back() > 0)) {
    diag.error(body.where(), at + ".weights: all zero");
    return {false, {}};
  }
  for (double& x : cum) x /= cum.back();
  return {true, [=](double u) {
            const auto k = std::upper_bound(cum.begin(), cum.end(), u) - cum.begin();
            return values[std::min<std::size_t>(static_cast<std::size_t>(k), values.size() - 1)];
          }};
}

Parsed distribution(const Value& v, const ParamSpec& spec, const std::string& at,
                    Diagnostics& diag) {
  static const std::vector<std::string> kKinds = {"uniform", "normal", "lognormal", "triangular",
                                                  "choice"};
  if (!v.is_map() || v.as_map().size() != 1) {
    diag.error(v.where(), fmt::format("{}: expected one of {{{}: ...}}, got {}", at,
                                      fmt::join(kKinds, ": ...}, {"), v.brief()));
    return {false, {}};
  }
  const auto& [kind, body] = v.as_map().front();
  const std::string here = at + "." + kind;
  if (kind == "choice") return choice(body, spec, here, diag);
  if (std::find(kKinds.begin(), kKinds.end(), kind) == kKinds.end()) {
    diag.error(body.key_where(),
               fmt::format("{}: unknown distribution '{}' (known: {}){}", at, kind,
                           fmt::join(kKinds, ", "), did_you_mean(kind, kKinds)));
    return {false, {}};
  }
  if (spec.type == ParamType::Integer && kind == "uniform") {  // the integers low..high
    double lo = 0, hi = 0;
    if (!pair_of(body, spec, here, diag, lo, hi)) return {false, {}};
    return {true, [=](double u) {
              return Value(
                  static_cast<std::int64_t>(std::min(hi, std::floor(lo + u * (hi - lo + 1.0)))));
            }};
  }
  if (spec.type != ParamType::Real) {
    diag.error(body.key_where(), fmt::format("{}: '{}' needs a real parameter; '{}' takes "
                                             "{{choice: [...]}}",
                                             at, kind, spec.name));
    return {false, {}};
  }
  if (kind == "normal" || kind == "lognormal")
    return normal_like(body, spec, here, kind == "lognormal", diag);
  if (kind == "uniform") {
    double lo = 0, hi = 0;
    if (!pair_of(body, spec, here, diag, lo, hi)) return {false, {}};
    return {true, [=](double u) { return real_value(lo + u * (hi - lo)); }};
  }
  // triangular [low, mode, high]: the inverse of its piecewise-quadratic CDF
  if (!body.is_list() || body.as_list().size() != 3) {
    diag.error(body.where(), here + ": expected [low, mode, high]");
    return {false, {}};
  }
  bool ok = true;
  const double a = real_of(spec, body.as_list()[0], diag, ok);
  const double m = real_of(spec, body.as_list()[1], diag, ok);
  const double b = real_of(spec, body.as_list()[2], diag, ok);
  if (ok && !(a <= m && m <= b && a < b)) {
    diag.error(body.where(), here + ": needs low <= mode <= high, low < high");
    ok = false;
  }
  if (!ok) return {false, {}};
  const double fm = (m - a) / (b - a);
  return {true, [=](double u) {
            return real_value(u < fm ? a + std::sqrt(u * (b - a) * (m - a))
                                     : b - std::sqrt((1 - u) * (b - a) * (b - m)));
          }};
}

}  // namespace

std::vector<std::vector<double>> unit_design(const std::string& design, std::size_t n,
                                             std::size_t d, std::uint64_t seed, bool scramble) {
  std::mt19937_64 g(seed);
  std::vector<std::vector<double>> u(n, std::vector<double>(d));
  if (design == "morris") {  // n trajectories of d + 1 points (Morris 1991)
    // 4 levels 0, 1/3, 2/3, 1 and steps of Delta = 2/3 (two levels: p / (2 (p - 1)), Morris's
    // choice, which no grid point misses); each trajectory moves every axis once, in a random
    // order, up from the lower two levels and down from the upper two. Levels 0 and 1 are the
    // distributions' bounds: draw_sample refuses unbounded ones for this design.
    u.assign(n * (d + 1), std::vector<double>(d));
    for (std::size_t t = 0; t < n; ++t) {
      std::vector<int> level(d);
      for (int& l : level) l = static_cast<int>(g() % 4);
      std::vector<std::size_t> order(d);
      std::iota(order.begin(), order.end(), 0);
      for (std::size_t i = d; i > 1; --i) std::swap(order[i - 1], order[g() % i]);
      for (std::size_t step = 0; step <= d; ++step) {
        if (step > 0) {
          int& l = level[order[step - 1]];
          l = l < 2 ? l + 2 : l - 2;
        }
        for (std::size_t k = 0; k < d; ++k) u[t * (d + 1) + step][k] = level[k] / 3.0;
      }
    }
  } else if (design == "saltelli") {  // A (n), B (n), then AB_k (n each): A with axis k from B
    const auto ab = unit_design("sobol", n, 2 * d, seed, scramble);
    u.assign(n * (d + 2), std::vector<double>(d));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < d; ++k) {
        u[i][k] = ab[i][k];
        u[n + i][k] = ab[i][d + k];
        for (std::size_t m = 0; m < d; ++m)
          u[(2 + m) * n + i][k] = m == k ? ab[i][d + k] : ab[i][k];
      }
  } else if (design == "monte_carlo") {
    for (auto& row : u)
      for (double& x : row) x = unit(g);
  } else if (design == "lhs") {
    for (std::size_t k = 0; k < d; ++k) {
      std::vector<std::size_t> perm(n);
      std::iota(perm.begin(), perm.end(), 0);
      for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[g() % i]);  // Fisher-Yates
      for (std::size_t i = 0; i < n; ++i)
        u[i][k] = (static_cast<double>(perm[i]) + unit(g)) / static_cast<double>(n);
    }
  } else {  // sobol: the origin, then Boost's 64-bit sequence (which starts after the origin:
            // the first 2^k points with it are the balanced net); a random XOR mask per axis
            // (a digital shift, which keeps the balance)
    boost::random::sobol s(d);
    std::vector<std::uint64_t> mask(d, 0);
    if (scramble)
      for (auto& m : mask) m = g();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < d; ++k) {
        const std::uint64_t x = (i == 0 ? 0 : static_cast<std::uint64_t>(s())) ^ mask[k];
        u[i][k] = (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53;
      }
  }
  return u;
}

const ParamSpec& seed_spec() {
  static const ParamSpec spec =
      Param::integer("seed", "The instance's random seed (a sampled pseudo-parameter)")
          .range(0, 4294967295.0)
          .def(1);
  return spec;
}

SampleDesign draw_sample(const Value& sample, const Component& c, std::uint64_t seed,
                         Diagnostics& diag) {
  std::vector<std::string> known;
  for (const auto& s : c.params) known.push_back(s.name);
  return draw_design(
      sample,
      [&](const std::string& name, const Value& dist, Diagnostics& d) -> const ParamSpec* {
        auto found = std::find_if(c.params.begin(), c.params.end(),
                                  [&](const ParamSpec& s) { return s.name == name; });
        if (found != c.params.end()) return &*found;
        if (name == "seed") return &seed_spec();
        d.error(dist.key_where(), fmt::format("sample.params: unknown parameter '{}' of {}{}", name,
                                              c.name, did_you_mean(name, known)));
        return nullptr;
      },
      seed, diag);
}

SampleDesign draw_design(const Value& sample, const SpecLookup& lookup, std::uint64_t seed,
                         Diagnostics& diag) {
  SampleDesign out;
  const std::size_t errors = diag.errors.size();
  if (!sample.is_map()) {
    diag.error(sample.where(), "'sample' must be a mapping {design, points, params}");
    return out;
  }
  for (const auto& [k, v] : sample.as_map())
    if (k != "design" && k != "points" && k != "seed" && k != "params" && k != "scramble")
      diag.error(v.key_where(), fmt::format("sample: unknown key '{}' (known: design, points, "
                                            "seed, scramble, params)",
                                            k));
  const Value* design = need(sample, "design", "sample", diag);
  const Value* points = need(sample, "points", "sample", diag);
  const Value* params = need(sample, "params", "sample", diag);
  if (!design || !points || !params) return out;
  const std::vector<std::string> designs = {"monte_carlo", "lhs", "sobol", "saltelli", "morris"};
  const std::string d = design->is_string() ? design->as_string() : "";
  if (std::find(designs.begin(), designs.end(), d) == designs.end())
    diag.error(design->where(),
               fmt::format("sample.design: '{}' is not a design (known: {}){}", design->brief(),
                           fmt::join(designs, ", "), did_you_mean(d, designs)));
  const bool int_points = points->kind() == Value::Kind::Int;
  const std::int64_t n = int_points ? static_cast<std::int64_t>(points->as_real()) : 0;
  if (!int_points || n < 1 || n > 1000000)
    diag.error(points->where(),
               fmt::format("sample.points: an integer in [1, 1000000], got {}", points->brief()));
  else if ((d == "sobol" || d == "saltelli") && (n & (n - 1)) != 0)
    diag.error(points->where(),
               fmt::format("sample.points: a {} design needs a power of two (the Sobol balance "
                           "holds at 2^k points), got {}; nearest: {} or {}",
                           d, n, std::int64_t{1} << static_cast<int>(std::floor(std::log2(n))),
                           std::int64_t{1} << static_cast<int>(std::ceil(std::log2(n)))));
  bool scramble = true;
  if (const Value* s = sample.find("scramble")) {
    if (s->kind() == Value::Kind::Bool)
      scramble = s->as_bool();
    else
      diag.error(s->where(), "sample.scramble: true or false");
  }
  std::uint64_t sd = seed;
  if (const Value* s = sample.find("seed")) {
    if (s->kind() == Value::Kind::Int && s->as_real() >= 0)
      sd = static_cast<std::uint64_t>(s->as_real());
    else
      diag.error(s->where(), "sample.seed: an integer >= 0");
  }
  if (!params->is_map() || params->as_map().empty()) {
    diag.error(params->where(), "sample.params: map each uncertain parameter to a distribution");
    return out;
  }
  std::vector<Quantile> qs;
  for (const auto& [name, dist] : params->as_map()) {
    const ParamSpec* spec = lookup(name, dist, diag);
    if (!spec) continue;
    Parsed p = distribution(dist, *spec, "sample.params." + name, diag);
    if (!p.ok) continue;
    if (d == "morris" && !p.bounded) {
      diag.error(dist.where(), fmt::format("sample.params.{}: a Morris design reaches the "
                                           "distribution's bounds; give it a truncate range",
                                           name));
      continue;
    }
    out.names.push_back(name);
    out.specs.push_back(spec);
    qs.push_back(std::move(p.q));
  }
  if (diag.errors.size() != errors) return SampleDesign{};
  if (d == "morris")
    for (std::size_t k = 0; k < out.specs.size(); ++k)
      if (out.specs[k]->type != ParamType::Real) {
        diag.error(params->where(), fmt::format("sample.params.{}: a Morris design needs ordered "
                                                "(real) parameters; a choice has no elementary "
                                                "effect",
                                                out.names[k]));
        return SampleDesign{};
      }
  const std::size_t rows_per_point = d == "saltelli" ? qs.size() + 2
                                     : d == "morris" ? qs.size() + 1
                                                     : 1;
  if (static_cast<double>(n) * static_cast<double>(rows_per_point) > 1e6) {
    diag.error(points->where(),
               fmt::format("sample.points: {} points of a {} design over {} parameters make {} "
                           "instances, more than the 1000000 a design may have",
                           n, d, qs.size(), static_cast<double>(n) * rows_per_point));
    return SampleDesign{};
  }
  if (d == "saltelli" && qs.size() < 2) {
    diag.error(params->where(), "sample.params: a Saltelli design needs at least 2 parameters");
    return SampleDesign{};
  }
  const auto u = unit_design(d, static_cast<std::size_t>(n), qs.size(), sd, scramble);
  for (const auto& row : u) {
    std::vector<Value> point;
    for (std::size_t k = 0; k < qs.size(); ++k)
      point.push_back(resolve_param(*out.specs[k], qs[k](row[k])));
    out.points.push_back(std::move(point));
  }
  return out;
}

}  // namespace maic
