// Structure-of-arrays copies of per-particle 3-vectors and quaternions: one array per component,
// so that the particle loop of a step (particle_kernel.hpp) loads four particles' x into one
// register without a transpose. Element access goes through Eigen values of the same bits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace maic::dem::detail {

struct Soa3 {
  std::vector<double> x, y, z;

  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
  }
  Eigen::Vector3d operator[](int i) const { return {x[i], y[i], z[i]}; }
  void set(int i, const Eigen::Vector3d& v) {
    x[i] = v.x();
    y[i] = v.y();
    z[i] = v.z();
  }
  void add(int i, const Eigen::Vector3d& v) {  // Eigen's += : one add per component
    x[i] += v.x();
    y[i] += v.y();
    z[i] += v.z();
  }
  void sub(int i, const Eigen::Vector3d& v) {
    x[i] -= v.x();
    y[i] -= v.y();
    z[i] -= v.z();
  }
  void load(const std::vector<Eigen::Vector3d>& a) {
    resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) set(static_cast<int>(i), a[i]);
  }
  void store(std::vector<Eigen::Vector3d>& a) const {
    a.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) a[i] = (*this)[static_cast<int>(i)];
  }
};

struct SoaQuat {
  std::vector<double> x, y, z, w;

  Eigen::Quaterniond operator[](int i) const { return {w[i], x[i], y[i], z[i]}; }
  void set(int i, const Eigen::Quaterniond& q) {
    x[i] = q.x();
    y[i] = q.y();
    z[i] = q.z();
    w[i] = q.w();
  }
  void load(const std::vector<Eigen::Quaterniond>& a) {
    for (auto* v : {&x, &y, &z, &w}) v->resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) set(static_cast<int>(i), a[i]);
  }
  void store(std::vector<Eigen::Quaterniond>& a) const {
    a.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) a[i] = (*this)[static_cast<int>(i)];
  }
};

// The particles' dynamic state while System::advance runs (the particle arrays of ParticleState
// hold it between runs: loaded at the start of a run, stored at its end).
struct RunState {
  Soa3 position, velocity, omega, force, torque;
  Soa3 position_at_build;  // the positions of the last neighbour build
  SoaQuat orientation;
};

}  // namespace maic::dem::detail
