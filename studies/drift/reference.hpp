// The drift study's reference chains: the same products as the chain under test, from the
// same inputs promoted exactly, in high precision. Two implementations:
//  * MpfrQuaternionChain / MpfrMatrixChain: MPFR's C interface with every temporary
//    allocated once and the precision fixed once (issue 7: the cheapest way to a ≥ 256-bit
//    step; no allocation per step): a quaternion step is 16 mul + 12 add, a matrix step
//    27 mul + 18 add, each rounded to the working precision.
//    The inputs are stored at their own precision (24, 53 or 64 bits), which keeps each
//    multiplication a 4-limb × 1-limb product.
//  * GenericChain<T>: the same product through rot::compose in a Boost.Multiprecision type —
//    the cpp_bin_float fallback, and the cross-check of the C-interface code in the tests.
// The chain convention: R_1 = S_1, R_n = R_{n−1} · S_n (each new step composed on the right,
// as body-frame increments are integrated); the same in the chain under test.
#pragma once

#include <mpfr.h>

#include <array>
#include <limits>
#include <type_traits>

#include "rot/matrix.hpp"
#include "rot/quaternion.hpp"

namespace rot::studies::drift {

template <class In>
void mpfr_set_exact(mpfr_t dst, const In& v) {
  if constexpr (std::is_same_v<In, float>) mpfr_set_flt(dst, v, MPFR_RNDN);
  else if constexpr (std::is_same_v<In, double>) mpfr_set_d(dst, v, MPFR_RNDN);
  else mpfr_set_ld(dst, v, MPFR_RNDN);
}

template <class In>
constexpr mpfr_prec_t input_precision() {
  return std::numeric_limits<In>::digits;
}

template <int Count>
class MpfrArray {
 public:
  explicit MpfrArray(mpfr_prec_t prec) {
    for (auto& v : v_) mpfr_init2(v, prec);
  }
  ~MpfrArray() {
    for (auto& v : v_) mpfr_clear(v);
  }
  MpfrArray(const MpfrArray&) = delete;
  MpfrArray& operator=(const MpfrArray&) = delete;
  mpfr_ptr operator[](int i) { return v_[static_cast<std::size_t>(i)]; }
  mpfr_srcptr operator[](int i) const { return v_[static_cast<std::size_t>(i)]; }
  void swap(MpfrArray& other) {
    for (int i = 0; i < Count; ++i) mpfr_swap(v_[static_cast<std::size_t>(i)], other.v_[static_cast<std::size_t>(i)]);
  }

 private:
  std::array<mpfr_t, Count> v_;
};

// Q ← Q · q for unit-ish quaternions whose components are inputs of type In.
template <class In>
class MpfrQuaternionChain {
 public:
  explicit MpfrQuaternionChain(mpfr_prec_t prec) : q_(prec), next_(prec), in_(input_precision<In>()), tmp_(prec) {}

  // R_1 = S_1 (exact: the input is representable).
  void start(const Quaternion<In>& s) {
    mpfr_set_exact(q_[0], s.w);
    mpfr_set_exact(q_[1], s.x);
    mpfr_set_exact(q_[2], s.y);
    mpfr_set_exact(q_[3], s.z);
  }

  void step(const Quaternion<In>& s) {
    mpfr_set_exact(in_[0], s.w);
    mpfr_set_exact(in_[1], s.x);
    mpfr_set_exact(in_[2], s.y);
    mpfr_set_exact(in_[3], s.z);
    // Hamilton product p·s, p = q_ (conventions.hpp):
    //   w = pw sw − px sx − py sy − pz sz      x = pw sx + px sw + py sz − pz sy
    //   y = pw sy − px sz + py sw + pz sx      z = pw sz + px sy − py sx + pz sw
    const mpfr_srcptr pw = q_[0], px = q_[1], py = q_[2], pz = q_[3];
    const mpfr_srcptr sw = in_[0], sx = in_[1], sy = in_[2], sz = in_[3];
    constexpr mpfr_rnd_t r = MPFR_RNDN;
    mpfr_ptr w = next_[0], x = next_[1], y = next_[2], z = next_[3];
    // Each component: four products, each rounded to the working precision, summed left to
    // right (16 mul + 12 add/sub). Measured on this machine faster than a running
    // mpfr_fma sum (≈ 0.8–1.1 µs against 1.2–1.6 µs per step): MPFR's fma forms the exact
    // product in a temporary first.
    mpfr_ptr t = tmp_[0];
    mpfr_mul(w, pw, sw, r);
    mpfr_mul(t, px, sx, r); mpfr_sub(w, w, t, r);
    mpfr_mul(t, py, sy, r); mpfr_sub(w, w, t, r);
    mpfr_mul(t, pz, sz, r); mpfr_sub(w, w, t, r);
    mpfr_mul(x, pw, sx, r);
    mpfr_mul(t, px, sw, r); mpfr_add(x, x, t, r);
    mpfr_mul(t, py, sz, r); mpfr_add(x, x, t, r);
    mpfr_mul(t, pz, sy, r); mpfr_sub(x, x, t, r);
    mpfr_mul(y, pw, sy, r);
    mpfr_mul(t, px, sz, r); mpfr_sub(y, y, t, r);
    mpfr_mul(t, py, sw, r); mpfr_add(y, y, t, r);
    mpfr_mul(t, pz, sx, r); mpfr_add(y, y, t, r);
    mpfr_mul(z, pw, sz, r);
    mpfr_mul(t, px, sy, r); mpfr_add(z, z, t, r);
    mpfr_mul(t, py, sx, r); mpfr_sub(z, z, t, r);
    mpfr_mul(t, pz, sw, r); mpfr_add(z, z, t, r);
    q_.swap(next_);
  }

  // Copies the state into `out` (any mpfr_t of at least this precision keeps it exactly).
  void get(mpfr_ptr out[4]) const {
    for (int i = 0; i < 4; ++i) mpfr_set(out[i], q_[i], MPFR_RNDN);
  }
  mpfr_srcptr component(int i) const { return q_[i]; }

 private:
  MpfrArray<4> q_, next_, in_;
  MpfrArray<1> tmp_;
};

// R ← R · M for matrices whose entries are inputs of type In.
template <class In>
class MpfrMatrixChain {
 public:
  explicit MpfrMatrixChain(mpfr_prec_t prec) : m_(prec), next_(prec), in_(input_precision<In>()), tmp_(prec) {}

  void start(const Mat3<In>& s) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mpfr_set_exact(m_[3 * i + j], s.m[i][j]);
  }

  void step(const Mat3<In>& s) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mpfr_set_exact(in_[3 * i + j], s.m[i][j]);
    constexpr mpfr_rnd_t r = MPFR_RNDN;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        mpfr_ptr e = next_[3 * i + j];
        mpfr_ptr t = tmp_[0];
        mpfr_mul(e, m_[3 * i + 0], in_[0 + j], r);
        mpfr_mul(t, m_[3 * i + 1], in_[3 + j], r);
        mpfr_add(e, e, t, r);
        mpfr_mul(t, m_[3 * i + 2], in_[6 + j], r);
        mpfr_add(e, e, t, r);
      }
    }
    m_.swap(next_);
  }

  mpfr_srcptr entry(int i, int j) const { return m_[3 * i + j]; }

 private:
  MpfrArray<9> m_, next_, in_;
  MpfrArray<1> tmp_;
};

// The same chain in any Boost.Multiprecision type T (cpp_bin_float fallback, test oracle).
template <class T, class In>
class GenericQuaternionChain {
 public:
  void start(const Quaternion<In>& s) { q_ = promote(s); }
  void step(const Quaternion<In>& s) { q_ = compose(q_, promote(s)); }
  const Quaternion<T>& state() const { return q_; }
  static Quaternion<T> promote(const Quaternion<In>& s) { return {T(s.w), T(s.x), T(s.y), T(s.z)}; }

 private:
  Quaternion<T> q_;
};

template <class T, class In>
class GenericMatrixChain {
 public:
  void start(const Mat3<In>& s) { m_ = promote(s); }
  void step(const Mat3<In>& s) { m_ = compose(m_, promote(s)); }
  const Mat3<T>& state() const { return m_; }
  static Mat3<T> promote(const Mat3<In>& s) {
    Mat3<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = T(s.m[i][j]);
    return r;
  }

 private:
  Mat3<T> m_;
};

}  // namespace rot::studies::drift
