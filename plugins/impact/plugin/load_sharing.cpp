#include "plugin/load_sharing.hpp"

#include <cmath>
#include <numbers>

#include "engine/contact_mechanics.hpp"
#include "maic/errors.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The inverse standard normal CDF (Acklam's rational approximation, relative error 1.2e-9).
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - 0.02425) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double keyed_uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t x = splitmix64(splitmix64(splitmix64(seed) ^ a) ^ b);
  return (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53;
}

std::int64_t poisson_from_uniform(double mean, double u) {
  if (!(mean >= 0) || !std::isfinite(mean)) throw Error("poisson: the mean must be >= 0");
  if (mean == 0) return 0;
  if (mean > 500) {
    const double k = std::floor(mean + std::sqrt(mean) * normal_quantile(u) + 0.5);
    return static_cast<std::int64_t>(std::max(0.0, k));
  }
  double p = std::exp(-mean), cdf = p;
  std::int64_t k = 0;
  while (cdf < u && k < 100000) {
    ++k;
    p *= mean / static_cast<double>(k);
    cdf += p;
    if (p < 1e-300 && static_cast<double>(k) > mean) break;  // the tail is exhausted
  }
  return k;
}

std::vector<GuestRow> share_loads(const Table& t, const std::vector<std::size_t>& rows,
                                  const std::vector<double>& force, const LoadSharingInput& in) {
  using std::numbers::pi;
  const std::vector<double>* R_col =
      t.has("effective_radius") ? &t.f64("effective_radius") : nullptr;
  // The hosts' own contact: Hertz with the host material on both sides (Hertz 1882, K = 4E*/3).
  const double E_hh = contact::reduced_modulus(in.host.youngs_modulus, in.host.poisson_ratio,
                                               in.host.youngs_modulus, in.host.poisson_ratio);
  const double K_hh = 4 * E_hh / 3;
  const std::vector<double> levels = in.shared ? in.coverage : std::vector<double>{0.0};
  std::vector<GuestRow> out;
  out.reserve(levels.size() * rows.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    for (std::size_t r : rows) {
      GuestRow g;
      g.row = r;
      g.coverage = levels[k];
      const double F = force[r];
      if (!in.shared) {
        g.guest_load = F;
        out.push_back(g);
        continue;
      }
      const double R_star = R_col ? (*R_col)[r] : in.host_radius / 2;
      if (!(R_star > in.guest_radius) || !std::isfinite(R_star))
        throw Error("input 'collisions': row " + std::to_string(r) + ": effective_radius = " +
                    format_g(R_star) + " m is not larger than the guest radius " +
                    format_g(in.guest_radius) + " m (allowed range (guest_radius, inf) m)");
      const double a_hh =
          in.host_deformation ? contact::hertz_contact_radius(F, R_star, K_hh) : 0.0;
      const double rho2 = contact::loaded_disc_radius_squared(R_star, in.guest_radius, a_hh);
      g.host_disc_wider = a_hh * a_hh > 4 * R_star * in.guest_radius;
      g.disc_area = pi * rho2;
      // both surfaces' guests in the disc, plus the guest being pressed on
      const double mean = 2 * contact::guests_in_disc(levels[k], rho2, in.guest_radius);
      g.mean_loaded = 1 + mean;
      g.loaded = 1 + poisson_from_uniform(mean, keyed_uniform(in.seed, k, r));
      g.guest_load = F / static_cast<double>(g.loaded);
      out.push_back(g);
    }
  }
  return out;
}

}  // namespace maic::impact_plugin
