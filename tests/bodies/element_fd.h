// Finite-difference helpers for the element tests: perturb one global DOF of an element input (rotations by a
// small global spin applied on the left, R <- exp(h e_k) R; translations additively) and difference f or energy.
#pragma once
#include <Eigen/Core>

#include "bodies/rotation_log.h"

namespace rtb::bodies::testing {

template <class Input>
Input perturbed(Input in, int k, double h) {
  const int node = k / 6, c = k % 6;
  if (c < 3)
    in.R[node] = rotation_exp(h * Eigen::Vector3d::Unit(c)) * in.R[node];
  else
    in.x[node][c - 3] += h;
  return in;
}

// Central differences of f: column k = (f(q + h_k e_k) - f(q - h_k e_k)) / (2 h_k), h_k = h_rot for rotation
// DOFs and h_len for translation DOFs.
template <int N, class Input, class Element>
Eigen::Matrix<double, N, N> fd_tangent(const Element& element, const Input& in, double h_rot, double h_len) {
  Eigen::Matrix<double, N, N> K;
  for (int k = 0; k < N; ++k) {
    const double h = (k % 6) < 3 ? h_rot : h_len;
    K.col(k) = (element(perturbed(in, k, h)).f - element(perturbed(in, k, -h)).f) / (2.0 * h);
  }
  return K;
}

template <int N, class Input, class Element>
Eigen::Matrix<double, N, 1> fd_energy_gradient(const Element& element, const Input& in, double h_rot, double h_len) {
  Eigen::Matrix<double, N, 1> g;
  for (int k = 0; k < N; ++k) {
    const double h = (k % 6) < 3 ? h_rot : h_len;
    g(k) = (element(perturbed(in, k, h)).energy - element(perturbed(in, k, -h)).energy) / (2.0 * h);
  }
  return g;
}

}  // namespace rtb::bodies::testing
