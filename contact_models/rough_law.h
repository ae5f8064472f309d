// Rough-surface normal contact law of the study in ../shared/paper ("The influence of particle
// surface roughness on elastic stiffness and dynamic response"), in pure functions with no LIGGGHTS
// dependency.
//
// Units: SI throughout (m, N, Pa, N/m, J).
//
// The law, Eqs. 3-12 of the paper, has three stages:
//   asperity-dominated   N = N_T1 (delta/delta_T1)^c                    delta <  delta_T1  (Eq. 5)
//   transitional         N = N_T2 ((delta-delta_1)/(delta_T2-delta_1))^b delta_T1 <= delta <
//   delta_T2 (Eq. 6) hertzian (offset)    N = 4/3 E* R*^0.5 (delta-delta_1-delta_2)^1.5  delta_T2
//   <= delta  (Eq. 7)
//
// Every threshold force carries the factor E* sqrt(R*) (Eqs. 3-4), and Eq. 9 divides it out again,
// so delta_T1, delta_T2, b and c depend on the roughness and the offsets only (docs/rough_law.md).
// `Stages` therefore holds the reduced law n = N / (E* sqrt(R*)) [m^1.5] and is built once per
// material pair; a contact multiplies by E* sqrt(R*), which costs one sqrt as in Hertz.
#ifndef LIGGGHTS_ROUGH_ROUGH_LAW_H
#define LIGGGHTS_ROUGH_ROUGH_LAW_H

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rough {

enum class Stage { none, asperity, transitional, hertzian };

inline const char *stage_name(Stage s) {
  switch (s) {
    case Stage::asperity:
      return "asperity";
    case Stage::transitional:
      return "transitional";
    case Stage::hertzian:
      return "hertzian";
    default:
      return "none";
  }
}

// Default offsets found by the paper's fit to Yimsiri & Soga (Eq. 14): delta_1 = 0.82 S_q*,
// delta_2 = 1.24 S_q*.
constexpr double default_delta_1_coefficient = 0.82;
constexpr double default_delta_2_coefficient = 1.24;

// Material-pair constants of the law, reduced by E* sqrt(R*).
struct Stages {
  double S_q = 0.0;       // combined roughness S_q* [m]
  double delta_1 = 0.0;   // offset of the transitional stage [m]
  double delta_2 = 0.0;   // additional offset of the hertzian stage [m]
  double delta_T1 = 0.0;  // overlap at N = N_T1 [m] (Eq. 10)
  double delta_T2 = 0.0;  // overlap at N = N_T2 [m] (Eq. 9)
  double b = 1.5;         // transitional exponent (Eq. 11)
  double c = 1.5;         // asperity exponent (Eq. 12)
  double n_T1 = 0.0;      // N_T1 / (E* sqrt(R*)) [m^1.5] (Eq. 3)
  double n_T2 = 0.0;      // N_T2 / (E* sqrt(R*)) [m^1.5] (Eq. 4)
  bool has_asperity_stage = false;
  bool smooth = true;  // S_q* = 0: pure Hertz (Eqs. 1-2)
  // Derived once so that a contact needs no division and one exp/log pair (normal_contact_scaled):
  double log_delta_T1 = 0.0;                 // ln(delta_T1)
  double log_span = 0.0;                     // ln(delta_T2 - delta_1)
  double asperity_slope = 0.0;               // n_T1 / delta_T1 [m^0.5]
  double transitional_slope = 0.0;           // n_T2 / (delta_T2 - delta_1) [m^0.5]
  double asperity_series[4] = {0, 0, 0, 0};  // binomial coefficients of (1+e)^(c-1), orders 1..4
  double transitional_series[4] = {0, 0, 0,
                                   0};  // binomial coefficients of (1+e)^(b-1), orders 1..4
};

// Memo of one contact's last exact power evaluation (normal_contact_memo): four doubles, so that it
// lives in LIGGGHTS' per-contact history as a plain array. Zero-initialised means "no reference
// yet".
enum PowerMemoSlot {
  memo_stage = 0,
  memo_x_ref = 1,
  memo_inv_x_ref = 2,
  memo_p_ref = 3,
  memo_size = 4
};

// Largest relative change of the stage variable for which the memo's series is used: the first
// omitted term of (1+e)^m, |binom(m,5)| e^5 < 0.02 e^5 for the paper's exponents, is below 1e-16
// relative for |e| <= 1e-3.
constexpr double memo_reach = 1e-3;

struct NormalContact {
  double N = 0.0;    // normal force [N]
  double k_N = 0.0;  // tangent stiffness dN/d(delta) [N/m]
  Stage stage = Stage::none;
};

// E* of Eq. 1 [Pa].
inline double effective_modulus(double E1, double nu1, double E2, double nu2) {
  return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

// R* of Eq. 1 [m]; a wall is R2 = infinity, which gives R* = R1.
inline double effective_radius(double R1, double R2 = std::numeric_limits<double>::infinity()) {
  if (std::isinf(R2)) return R1;
  return R1 * R2 / (R1 + R2);
}

// S_q* below Eq. 4 [m].
inline double combined_roughness(double S_q1, double S_q2) {
  return std::sqrt(S_q1 * S_q1 + S_q2 * S_q2);
}

// Eq. 8: Cavarretta's delta_2 from surface hardness H [Pa] and the shape length r [m].
inline double cavarretta_delta_2(double r, double H, double E_star) {
  const double x = 0.75 * M_PI * H / E_star;
  return r * x * x;
}

// Eq. 15 for one material: k_T / k_N = 2(1 - nu)/(2 - nu).
inline double tangential_stiffness_ratio(double nu) {
  return 2.0 * (1.0 - nu) / (2.0 - nu);
}

// Eq. 15 generalised to two materials as Mindlin's tangent over Hertz's tangent, 8G*/(2E*) =
// 4G*/E*, with G* = [(2 - nu1)/G1 + (2 - nu2)/G2]^-1; for equal materials it is exactly Eq. 15
// (derivation in docs/rough_law.md).
inline double tangential_stiffness_ratio(double E1, double nu1, double E2, double nu2) {
  const double G1 = E1 / (2.0 * (1.0 + nu1)), G2 = E2 / (2.0 * (1.0 + nu2));
  const double G_star = 1.0 / ((2.0 - nu1) / G1 + (2.0 - nu2) / G2);
  return 4.0 * G_star / effective_modulus(E1, nu1, E2, nu2);
}

// Eq. 14: Yimsiri & Soga's a_rough / a_smooth against the roughness index alpha (Eq. 13).
inline double yimsiri_soga_radius_ratio(double alpha) {
  return -2.8 / (alpha + 2.0) + 2.4;
}

// Builds the stages from S_q* and explicit offsets delta_1, delta_2 [m] (Eqs. 3, 4, 9-12).
// asperity_stage = false gives the Cavarretta model (N_T1 = delta_T1 = 0, delta_1 = 0 required).
inline Stages make_stages(double S_q_star, double delta_1, double delta_2,
                          bool asperity_stage = true) {
  if (!(S_q_star >= 0.0) || !std::isfinite(S_q_star))
    throw std::invalid_argument("rough law: S_q* must be finite and >= 0 m, got " +
                                std::to_string(S_q_star));
  if (!(delta_1 >= 0.0) || !(delta_2 >= 0.0) || !std::isfinite(delta_1) || !std::isfinite(delta_2))
    throw std::invalid_argument("rough law: delta_1 and delta_2 must be finite and >= 0 m");
  if (!asperity_stage && delta_1 != 0.0)
    throw std::invalid_argument("rough law: the Cavarretta model has delta_1 = 0");

  Stages s;
  s.S_q = S_q_star;
  s.delta_1 = delta_1;
  s.delta_2 = delta_2;
  if (S_q_star == 0.0) {
    // Eqs. 3-4 give N_T1 = N_T2 = 0: the hertzian stage holds from first touch, offset by delta_1 +
    // delta_2 (zero for the paper's offsets, which scale with S_q*), so S_q = 0 is exactly Eq. 1.
    s.delta_T2 = delta_1 + delta_2;
    s.delta_T1 = s.delta_T2;
    s.smooth = (delta_1 + delta_2 == 0.0);
    return s;
  }
  s.smooth = false;
  s.n_T1 = S_q_star * std::sqrt(2.0 * S_q_star);                   // Eq. 3 / (E* sqrt R*)
  s.n_T2 = 100.0 * s.n_T1;                                         // Eq. 4
  const double hertz_part = std::pow(0.75 * s.n_T2, 2.0 / 3.0);    // Eq. 9, first term
  s.delta_T2 = hertz_part + delta_1 + delta_2;                     // Eq. 9
  s.b = 1.5 * (1.0 + delta_2 / (s.delta_T2 - delta_1 - delta_2));  // Eq. 11
  if (asperity_stage) {
    s.has_asperity_stage = true;
    s.delta_T1 = std::pow(s.n_T1 / s.n_T2, 1.0 / s.b) * (s.delta_T2 - delta_1) + delta_1;  // Eq. 10
    s.c = 100.0 * s.b * s.delta_T1 * std::pow(s.delta_T1 - delta_1, s.b - 1.0) /
          std::pow(s.delta_T2 - delta_1, s.b);  // Eq. 12
  } else {
    s.n_T1 = 0.0;  // Cavarretta: no asperity stage, N_T1 = delta_T1 = 0
    s.delta_T1 = 0.0;
    s.c = s.b;
  }
  const auto binomials = [](double m, double *out) {  // binom(m, k) for k = 1..4
    double coefficient = 1.0;
    for (int k = 1; k <= 4; ++k) out[k - 1] = coefficient *= (m - (k - 1)) / k;
  };
  binomials(s.c - 1.0, s.asperity_series);
  binomials(s.b - 1.0, s.transitional_series);
  const double span = s.delta_T2 - delta_1;
  s.log_span = std::log(span);
  s.transitional_slope = s.n_T2 / span;
  if (s.delta_T1 > 0.0) {
    s.log_delta_T1 = std::log(s.delta_T1);
    s.asperity_slope = s.n_T1 / s.delta_T1;
  }
  return s;
}

// The paper's model: delta_1 = k1 S_q*, delta_2 = k2 S_q* (defaults 0.82 and 1.24).
inline Stages paper_stages(double S_q_star,
                           double delta_1_coefficient = default_delta_1_coefficient,
                           double delta_2_coefficient = default_delta_2_coefficient) {
  if (!(delta_1_coefficient >= 0.0) || !(delta_2_coefficient >= 0.0))
    throw std::invalid_argument("rough law: offset coefficients must be >= 0");
  return make_stages(S_q_star, delta_1_coefficient * S_q_star, delta_2_coefficient * S_q_star,
                     true);
}

// The Cavarretta model: delta_1 = 0, no asperity stage, delta_2 from Eq. 8 (or measured).
inline Stages cavarretta_stages(double S_q_star, double delta_2) {
  return make_stages(S_q_star, 0.0, delta_2, false);
}

inline Stage stage_at(const Stages &s, double delta) {
  if (!(delta > 0.0)) return Stage::none;
  if (delta >= s.delta_T2) return Stage::hertzian;
  return delta >= s.delta_T1 ? Stage::transitional : Stage::asperity;
}

// The power-law stages (Eqs. 5 and 6) written as N = scale n_T r^m with r = x / x_T: asperity x =
// delta, transitional x = delta - delta_1. r^(m-1) = exp((m-1)(ln x - ln x_T)) needs no division
// and is cheaper than pow; the slopes n_T / x_T are derived once in make_stages.
inline double power_stage_variable(const Stages &s, Stage stage, double delta) {
  return stage == Stage::asperity ? delta : delta - s.delta_1;
}
inline double power_stage_power(const Stages &s, Stage stage, double x) {  // r^(m-1), exactly
  return stage == Stage::asperity ? std::exp((s.c - 1.0) * (std::log(x) - s.log_delta_T1))
                                  : std::exp((s.b - 1.0) * (std::log(x) - s.log_span));
}
inline NormalContact power_stage_contact(const Stages &s, Stage stage, double scale, double x,
                                         double p) {
  const bool asperity = stage == Stage::asperity;
  NormalContact out;
  const double k = scale * (asperity ? s.asperity_slope : s.transitional_slope) * p;  // N / x
  out.N = k * x;                         // Eq. 5 or Eq. 6
  out.k_N = (asperity ? s.c : s.b) * k;  // d/d(delta) of Eq. 5 or Eq. 6
  out.stage = stage;
  return out;
}

// N(delta) and k_N = dN/d(delta) (the tangent stiffness), Eqs. 5-7, given scale = E* sqrt(R*)
// [N/m^1.5] (so that a caller with many contacts of one R* takes the square root once) and delta
// [m].
inline NormalContact normal_contact_scaled(const Stages &s, double scale, double delta) {
  const Stage stage = stage_at(s, delta);
  NormalContact out;
  if (stage == Stage::none) return out;
  if (stage == Stage::hertzian) {
    const double x = delta - s.delta_1 - s.delta_2;
    if (x <= 0.0) return out;  // only for S_q* = 0 with non-zero offsets: not yet touching
    const double root = std::sqrt(x);
    out.N = (4.0 / 3.0) * scale * x * root;  // Eq. 7 (Eq. 1 when the offsets vanish)
    out.k_N = 2.0 * scale * root;            // d/d(delta) of Eq. 7
    out.stage = Stage::hertzian;
    return out;
  }
  const double x = power_stage_variable(s, stage, delta);
  return power_stage_contact(s, stage, scale, x, power_stage_power(s, stage, x));
}

// As normal_contact_scaled, but the power r^(m-1) of the asperity or transitional stage is carried
// from the contact's previous exact evaluation by the binomial series of (1 + e)^(m-1), e = x/x_ref
// - 1, while |e| <= memo_reach (exact to rounding, see memo_reach); otherwise it is evaluated
// exactly and the memo re-referenced. In a wave the overlaps move by ~1e-6 of themselves, so
// exp/log is rarely needed.
inline NormalContact normal_contact_memo(const Stages &s, double scale, double delta,
                                         double *memo) {
  const Stage stage = stage_at(s, delta);
  if (stage != Stage::asperity && stage != Stage::transitional)
    return normal_contact_scaled(s, scale, delta);
  const double x = power_stage_variable(s, stage, delta);
  const double stage_code = static_cast<double>(stage);
  const double e = x * memo[memo_inv_x_ref] - 1.0;
  double p;
  if (memo[memo_stage] == stage_code && std::fabs(e) <= memo_reach) {
    const double *a = stage == Stage::asperity ? s.asperity_series : s.transitional_series;
    p = memo[memo_p_ref] * (1.0 + e * (a[0] + e * (a[1] + e * (a[2] + e * a[3]))));
  } else {
    p = power_stage_power(s, stage, x);
    memo[memo_stage] = stage_code;
    memo[memo_x_ref] = x;
    memo[memo_inv_x_ref] = 1.0 / x;
    memo[memo_p_ref] = p;
  }
  return power_stage_contact(s, stage, scale, x, p);
}

// N(delta) and k_N = dN/d(delta) (the tangent stiffness), Eqs. 5-7; E* [Pa], R* [m], delta [m].
inline NormalContact normal_contact(const Stages &s, double E_star, double R_star, double delta) {
  return normal_contact_scaled(s, E_star * std::sqrt(R_star), delta);
}

// Threshold forces N_T1, N_T2 [N] (Eqs. 3-4).
inline double N_T1(const Stages &s, double E_star, double R_star) {
  return s.n_T1 * E_star * std::sqrt(R_star);
}
inline double N_T2(const Stages &s, double E_star, double R_star) {
  return s.n_T2 * E_star * std::sqrt(R_star);
}

// Inverse of Eqs. 5-7: the overlap delta [m] that carries normal force N [N].
inline double overlap_at(const Stages &s, double E_star, double R_star, double N) {
  if (!(N >= 0.0) || !std::isfinite(N))
    throw std::invalid_argument("rough law: normal force must be finite and >= 0 N, got " +
                                std::to_string(N));
  if (N == 0.0) return 0.0;
  const double n = N / (E_star * std::sqrt(R_star));
  if (n >= s.n_T2) return std::pow(0.75 * n, 2.0 / 3.0) + s.delta_1 + s.delta_2;  // Eq. 7
  if (n >= s.n_T1)
    return s.delta_1 + (s.delta_T2 - s.delta_1) * std::pow(n / s.n_T2, 1.0 / s.b);  // Eq. 6
  return s.delta_T1 * std::pow(n / s.n_T1, 1.0 / s.c);                              // Eq. 5
}

// Fig. 2: the law's a_rough / a_smooth at the roughness index alpha = S_q* / delta_smooth (Eq. 13),
// with a = (R* delta)^0.5 at the same normal force N for both and delta_smooth from Eq. 1; compared
// with Yimsiri & Soga's Eq. 14. (The law is scale-free in delta / S_q*, so any N, E*, R* give the
// same ratio.)
inline double contact_radius_ratio(double alpha, double delta_1_coefficient,
                                   double delta_2_coefficient, double E_star, double R_star,
                                   double N) {
  const double delta_smooth = std::pow(0.75 * N / (E_star * std::sqrt(R_star)), 2.0 / 3.0);
  const Stages s = paper_stages(alpha * delta_smooth, delta_1_coefficient, delta_2_coefficient);
  return std::sqrt(overlap_at(s, E_star, R_star, N) / delta_smooth);
}

// Elastic energy W = integral of N d(delta) from 0 [J], stage by stage (docs/rough_law.md).
inline double elastic_energy(const Stages &s, double E_star, double R_star, double delta) {
  if (!(delta > 0.0)) return 0.0;
  const double scale = E_star * std::sqrt(R_star);
  const auto asperity_energy = [&](double d) {
    if (!s.has_asperity_stage || s.delta_T1 <= 0.0) return 0.0;
    return s.n_T1 * s.delta_T1 / (s.c + 1.0) * std::pow(d / s.delta_T1, s.c + 1.0);
  };
  const auto transitional_energy = [&](double d) {  // from delta_T1 to d
    if (s.n_T2 == 0.0) return 0.0;
    const double span = s.delta_T2 - s.delta_1;
    return s.n_T2 * span / (s.b + 1.0) *
           (std::pow((d - s.delta_1) / span, s.b + 1.0) -
            std::pow((s.delta_T1 - s.delta_1) / span, s.b + 1.0));
  };
  double w;
  if (delta < s.delta_T1) {
    w = asperity_energy(delta);
  } else if (delta < s.delta_T2) {
    w = asperity_energy(s.delta_T1) + transitional_energy(delta);
  } else {
    const double x = std::fmax(delta - s.delta_1 - s.delta_2, 0.0);
    const double xT2 = std::fmax(s.delta_T2 - s.delta_1 - s.delta_2, 0.0);
    w = asperity_energy(s.delta_T1) + transitional_energy(s.delta_T2) +
        (8.0 / 15.0) * (std::pow(x, 2.5) - std::pow(xT2, 2.5));
  }
  return scale * w;
}

}  // namespace rough

#endif
