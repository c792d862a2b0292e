// Coating quality by Alonso's population balance (Alonso Gamez 1992; thesis sec. 4.4.2,
// eqs 4.48-4.50): every host-host collision transfers one guest with probability P_t to one of
// the N guest sites of a host, so the covered fraction Q obeys dQ/dt = (2 P_t gamma / N)(1 - Q).
// SI throughout: diameters in m, rates in 1/s, times in s.
#pragma once

#include <cstddef>

namespace maic::coating {

// N_hex = (2 pi / sqrt 3) (D/d + 1)^2 [-]: guests of diameter d hexagonally packed on a sphere
// of diameter D + d (their centres' shell), each taking (sqrt 3 / 2) d^2. Thesis eq 4.48 with
// D the HOST and d the guest diameter (the text swaps them: ERRATA I37, M25). Thesis:
// D = 200 um, d = 200 nm -> 3,634,858.
double sites_hexagonal(double host_diameter, double guest_diameter);

// N_rnd = N_hex / lambda^2 [-], 1 < lambda <= 4/3 (thesis eq 4.49: random packing is looser
// by a factor lambda in spacing). lambda = 4/3 gives the thesis's 2,044,607.
double sites_random(double n_hex, double lambda);

// gamma = 2 n_hh / (hosts * window) [1/s]: the host-host collisions each host takes part in per
// unit time (every collision involves two hosts). Thesis eq 4.50 calls gamma_t "the number of
// host-host collisions in time t" and multiplies it by t: a count where a rate belongs (ERRATA
// I38, M26). Thesis: 968 in 0.1 s among 1000 hosts -> 19.36 /s.
double per_host_collision_rate(std::size_t host_host_collisions, std::size_t hosts, double window);

// Q(t) = 1 - exp(-2 P_t gamma t / N) [-] (thesis eq 4.50, with gamma a rate). P_t in [0, 1],
// gamma >= 0 [1/s], t >= 0 [s], N > 0.
double alonso_quality(double transfer_probability, double gamma, double t, double sites);

}  // namespace maic::coating
