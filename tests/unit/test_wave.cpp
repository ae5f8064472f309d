// Unit tests of the wave analysis against independent references: closed forms of the FCC lattice,
// synthetic pulses with a known delay, transforms of signals with known spectra.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "study/material_source.h"
#include "wave/analytic.h"
#include "wave/chain_dynamics.h"
#include "wave/energy_balance.h"
#include "wave/picking.h"
#include "wave/phase_velocity.h"
#include "wave/pulse.h"
#include "wave/reseat_step.h"
#include "wave/signal_difference.h"
#include "wave/spectrum.h"

namespace {

// The paper's material (studies/paper.toml), spheres and walls of roughness S_q.
wave::Material paper_material(double S_q = 0.0) {
  return study::material_of_study(study::paper_study(), S_q);
}

// Ideal FCC (all contacts alike, rotations at the macroscopic rotation gamma/2): the standard
// result G = (k_N + k_T) / (sqrt 2 d) for shear on a cube face, V_S = d sqrt((k_N + k_T) / (2 m)),
// derived independently of the layer chain in docs/wave_analytic.md. A long sample approaches it.
TEST(FccAnalytic, LongWaveMatchesIdealLattice) {
  const wave::Material m = paper_material();
  const wave::FccChain k = wave::fcc_chain(m, 1e5, 20000);
  const wave::LongWave lw = wave::fcc_long_wave(k);
  const double d = k.geometry.d_out;
  const wave::ContactStiffness c =
      wave::contact_at(m, m.stages_pair(), m.R_star_pair(), k.geometry.N_out);
  const double geometric = 3.0 * c.N / d;  // pre-stress turning with the contact normals (docs)
  const double V_ideal = d * std::sqrt((c.k_N + c.k_T + geometric) / (2.0 * m.mass()));
  EXPECT_NEAR(lw.V_S / V_ideal, 1.0, 1e-4);
  EXPECT_NEAR(lw.theta_per_gamma, 0.5, 1e-3);
  // P-wave: M = 4 (k_N c^2 + (k_T + N/d)(1 - c^2)) h / d_xy^2 with c^2 = 1/2
  const double V_P_ideal = d * std::sqrt((c.k_N + c.k_T + 2.0 * c.N / d) / m.mass());
  EXPECT_NEAR(lw.V_P / V_P_ideal, 1.0, 1e-4);
}

// Anisotropic stress (docs/anisotropic_stress.md). The construction carries each principal stress
// (its Love-Weber average), and the layer chain's S-wave along z feels the in-layer rows of its
// polarisation only through their k_T in the rotation balance. Independent references: the
// isotropic lattice at sigma' = sigma_z, whose every force equals the anisotropic lattice's N_out and
// (for sigma_y = sigma_z) N_y, so V_S,zy must equal its V_S to the O(delta/D) change of geometry that
// sigma_x leaves; and the mirror x <-> y, which swaps the polarisations exactly.
TEST(FccAnisotropic, CarriesEachPrincipalStress) {
  const wave::Material m = paper_material(1e-6);
  packing::FccInput in;
  in.D = m.D;
  in.E_star_pp = in.E_star_pw = m.E_star();
  in.pp = m.stages_pair();
  in.pw = m.stages_wall();
  in.sigma = 1e5;
  in.ratios = {0.8, 1.25};
  in.layers_z = 40;
  const packing::FccState g = packing::fcc_prestress(in);
  const double z = 3e5 / (1 + 0.8 + 1.25);
  EXPECT_NEAR(g.sigma[2] / z, 1.0, 1e-15);
  EXPECT_NEAR(packing::fcc_sigma_xx(in, g) / (0.8 * z), 1.0, 1e-12);
  EXPECT_NEAR(packing::fcc_sigma_yy(in, g) / (1.25 * z), 1.0, 1e-12);
  EXPECT_NEAR(packing::fcc_sigma_zz(g) / z, 1.0, 1e-12);
  EXPECT_GT(g.N_y, 2.0 * g.N_x);  // the rows carry what the inter-layer contacts do not
  in.ratios = {0.4, 1.0};         // below sigma_z / 2: no in-layer force in x can carry it
  EXPECT_THROW(packing::fcc_prestress(in), std::invalid_argument);
}

TEST(FccAnisotropic, PolarisationFollowsItsInLayerRows) {
  for (double S_q : {0.0, 1e-6}) {
    const wave::Material m = paper_material(S_q);
    const packing::StressRatios k{0.6, 1.0};
    const double sigma_z = 3e5 / (1 + 0.6 + 1.0);
    const wave::LongWave zx = wave::fcc_long_wave(wave::fcc_chain(m, 1e5, 200, 4, k, 'x'));
    const wave::LongWave zy = wave::fcc_long_wave(wave::fcc_chain(m, 1e5, 200, 4, k, 'y'));
    const wave::LongWave iso = wave::fcc_long_wave(wave::fcc_chain(m, sigma_z, 200));
    EXPECT_NEAR(zy.V_S / iso.V_S, 1.0, 1e-4);  // measured 1.5e-5 (S_q 1 um, 40 layers)
    EXPECT_LT(zx.V_S / zy.V_S, 0.95);          // sigma_x's weaker rows turn the spheres more
    EXPECT_NEAR(zx.V_P / iso.V_P, 1.0, 1e-4);  // the P-wave sees the inter-layer contacts only
    const wave::LongWave mirror =
        wave::fcc_long_wave(wave::fcc_chain(m, 1e5, 200, 4, {1.0, 0.6}, 'y'));
    EXPECT_NEAR(mirror.V_S / zx.V_S, 1.0, 1e-12);
  }
}

// The layer chain without walls is a periodic lattice: its acoustic branch at small k gives the
// long-wave velocity, and a uniform shear strain with theta = theta_per_gamma gamma is in
// equilibrium.
TEST(FccChain, UniformShearIsStatic) {
  const wave::Material m = paper_material(1e-6);
  const wave::FccChain k = wave::fcc_chain(m, 3e5, 200);
  const wave::LongWave lw = wave::fcc_long_wave(k);
  wave::ChainState s(k.layers);
  const double gamma = 1e-7;
  for (int n = 0; n < k.layers; ++n) {
    s.u[n] = gamma * (k.geometry.z_first + n * k.geometry.h);
    s.theta[n] = lw.theta_per_gamma * gamma;
  }
  wave::ChainLoads loads;
  wave::chain_loads(k, true, s, 0.0, loads);
  const double F_scale = k.K_x * gamma * k.geometry.h;
  for (int n = 1; n + 1 < k.layers; ++n) {
    EXPECT_NEAR(loads.F[n] / F_scale, 0.0, 1e-9) << "layer " << n;
    EXPECT_NEAR(loads.M[n] / (F_scale * k.r), 0.0, 1e-9) << "layer " << n;
  }
}

TEST(RandomAnalytic, AffineIsotropicModuli) {
  // With k_T = 0 the affine isotropic packing has G / K = 3/5 (Poisson's ratio 1/4); with the
  // paper's k_T G = C_N phi (2 k_N + 3 k_T) / (10 pi D).
  const wave::Material m = paper_material();
  const wave::RandomAnalytic r = wave::random_isotropic(m, 1e5, 0.6, 6.0);
  const double phi = 1 / 1.6;
  EXPECT_NEAR(r.G, 6.0 * phi * (2 * r.k_N + 3 * r.k_T) / (10 * M_PI * m.D), 1e-9 * r.G);
  // central forces only (k_T = 0): the affine isotropic packing has Poisson's ratio 1/4, G / K =
  // 3/5
  const double G_central = 6.0 * phi * 2 * r.k_N / (10 * M_PI * m.D);
  EXPECT_NEAR(G_central / r.K, 0.6, 1e-12);
  // mean contact force from the Love-Weber trace: sigma' = C_N phi N / (pi D^2)
  EXPECT_NEAR(6.0 * phi * r.N / (M_PI * m.D * m.D), 1e5, 1e-6);
  EXPECT_THROW(wave::random_isotropic(m, -1.0, 0.6, 6.0), std::invalid_argument);
}

wave::WallSignals synthetic(double delay, double gain, double record_dt, double t_end,
                            double f = 2e4) {
  wave::Pulse p;
  p.f = f;
  wave::WallSignals w;
  w.record_dt = record_dt;
  for (double t = 0; t <= t_end; t += record_dt) {
    // the transmitted stress of the paper's pulse ~ -velocity of the wall
    const double v = t <= p.duration() ? std::sin(2 * M_PI * f * t) : 0.0;
    const double tr = t - delay;
    const double vr = (tr >= 0 && tr <= p.duration()) ? std::sin(2 * M_PI * f * tr) : 0.0;
    w.input.t.push_back(t), w.input.y.push_back(p.X(t));
    w.transmitter.t.push_back(t), w.transmitter.y.push_back(-1000 * v);
    w.receiver.t.push_back(t), w.receiver.y.push_back(-1000 * gain * vr);
  }
  return w;
}

// A run of the paper's pulse (20 kHz, one period) between walls 0.1 m apart.
wave::RunInfo synthetic_run() {
  wave::RunInfo r;
  r.direction = "x";
  r.f = 2e4;
  r.T_pulse = 5e-5;
  r.z_bottom = 0;
  r.z_top = 0.1;
  return r;
}

TEST(Picking, PeakToPeakReturnsTheDelay) {
  const wave::RunInfo r = synthetic_run();
  for (double delay : {1.234567e-4, 3.5e-4}) {
    const wave::WallSignals w = synthetic(delay, 0.7, 1e-7, delay + 2e-4);
    const wave::Velocity v = wave::peak_to_peak(r, w);
    ASSERT_TRUE(v.ok) << v.why;
    EXPECT_NEAR(v.time, delay, 1e-9);  // parabolic refinement: far below the 1e-7 s sampling
    const wave::Velocity x = wave::cross_correlation(r, w);
    ASSERT_TRUE(x.ok) << x.why;
    EXPECT_NEAR(x.time, delay, 2e-9);
  }
}

TEST(Picking, ReportsInsteadOfGuessing) {
  const wave::RunInfo r = synthetic_run();
  // nothing arrives
  wave::WallSignals w = synthetic(1e-4, 0.0, 1e-7, 3e-4);
  EXPECT_FALSE(wave::peak_to_peak(r, w).ok);
  EXPECT_FALSE(wave::cross_correlation(r, w).ok);
  // a receiver with two equal peaks of the same sign a third of a period apart
  w = synthetic(1e-4, 1.0, 1e-7, 3e-4);
  for (std::size_t i = 0; i < w.receiver.t.size(); ++i) {
    const double t = w.receiver.t[i];
    w.receiver.y[i] = -1000 * (std::exp(-std::pow((t - 1.2e-4) / 3e-6, 2)) +
                               std::exp(-std::pow((t - 1.35e-4) / 3e-6, 2)));
  }
  const wave::Velocity v = wave::peak_to_peak(r, w);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.why.find("multiple peaks"), std::string::npos) << v.why;
  // a record that ends before the receiver peak has passed
  w = synthetic(1e-4, 1.0, 1e-7, 1.1e-4);
  EXPECT_FALSE(wave::peak_to_peak(r, w).ok);
}

// A dispersed arrival (paper Fig. 6 at low stress): a lobe of the transmitter's sign (first), an
// opposite lobe (opposite) half a period later and a second same-sign lobe of height 1 a period
// later (P = 160 us, about the 6 kHz of rough RLP trains at 0.1 MPa), with an optional slow
// opposite-sign drift before the arrival, in Gaussian lobes 20 us wide (far apart against their width).
wave::WallSignals dispersed(double first, double opposite, double drift) {
  wave::WallSignals w = synthetic(0, 0, 1e-7, 6e-4);
  const double t1 = 2e-4, P = 1.6e-4, s = 2e-5;
  const auto lobe = [&](double t, double c) { return std::exp(-std::pow((t - c) / s, 2)); };
  for (std::size_t i = 0; i < w.receiver.t.size(); ++i) {
    const double t = w.receiver.t[i];
    w.receiver.y[i] = -1000 * (first * lobe(t, t1) - opposite * lobe(t, t1 + P / 2) +
                               lobe(t, t1 + P) - drift * lobe(t, t1 - 1e-4));
  }
  return w;
}

TEST(Picking, WeakFirstLobeOfADispersedArrival) {
  const wave::RunInfo r = synthetic_run();
  const double t_T = 1.25e-5;  // the transmitter's first peak, a quarter period of 20 kHz
  // the first lobe at 60 % of the second: it is the first major peak
  wave::Velocity v = wave::peak_to_peak(r, dispersed(0.6, 1.2, 0));
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.time, 2e-4 - t_T, 1e-8);
  // ... with an opposite-sign drift a third of it before the arrival (a stored rough RLP record has
  // 0.36): still picked
  v = wave::peak_to_peak(r, dispersed(0.6, 1.2, 0.2));
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.time, 2e-4 - t_T, 1e-8);
  // ... and with a drift of two thirds of it (0.64-0.70 on four 6 D rough RLP records, whose picks are
  // right): still picked
  v = wave::peak_to_peak(r, dispersed(0.6, 1.2, 0.4));
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.time, 2e-4 - t_T, 1e-8);
  // the first lobe at 40 %: below the major-peak threshold, so the second lobe would pass as the first
  // (a period late, V 44 % low here); the opposite lobe before it says so, and there is no answer
  v = wave::peak_to_peak(r, dispersed(0.4, 1.2, 0));
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.why.find("the arrival's first lobe is too weak"), std::string::npos) << v.why;
  // ... also when the opposite lobe is only a little larger than the second lobe
  v = wave::peak_to_peak(r, dispersed(0.4, 1.05, 0));
  EXPECT_FALSE(v.ok) << v.time;
  // an opposite lobe smaller than the pick is not taken for a lobe of the arrival: the late pick
  // stands, the rule's limit (a missed first lobe with a weaker opposite lobe is not recognised)
  v = wave::peak_to_peak(r, dispersed(0.4, 0.9, 0));
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.time, 2e-4 + 1.6e-4 - t_T, 1e-8);
}

// A receiver that drifts: a same-sign ramp to 1 (kPa) over 0.4 ms with ripples of 3 % every 20 us (a
// packing still creeping after a short re-seating), then an arrival lobe of 0.6 on top at 0.5 ms. The
// ramp's ripples pass for the first major peak near 0.32 ms (V 56 % high here); it does not fall back,
// so there is no answer. A broad lobe (60 us wide, the 10 kHz of the weakest arrivals) falls back
// within two periods and is picked.
TEST(Picking, DriftingReceiverIsNoArrival) {
  const wave::RunInfo r = synthetic_run();
  const double t_T = 1.25e-5;
  wave::WallSignals w = synthetic(0, 0, 1e-7, 8e-4);
  for (std::size_t i = 0; i < w.receiver.t.size(); ++i) {
    const double t = w.receiver.t[i];
    w.receiver.y[i] = -1000 * (std::fmin(t / 4e-4, 1.0) + 0.03 * std::sin(2 * M_PI * t / 2e-5) +
                               0.6 * std::exp(-std::pow((t - 5e-4) / 2e-5, 2)));
  }
  wave::Velocity v = wave::peak_to_peak(r, w);
  EXPECT_FALSE(v.ok) << v.time;
  EXPECT_NE(v.why.find("drifting receiver"), std::string::npos) << v.why;
  for (std::size_t i = 0; i < w.receiver.t.size(); ++i)
    w.receiver.y[i] = -1000 * std::exp(-std::pow((w.receiver.t[i] - 3e-4) / 6e-5, 2));
  v = wave::peak_to_peak(r, w);
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.time, 3e-4 - t_T, 1e-7);
}

// A line of 101 spheres within 10-90 % of 0.1 m: each moves by a cosine lobe (the pulse's
// period, 50 us wide) arriving at z / V, V = 300 m/s. The least-squares slope through exact maxima is
// V; independent reference: the arrival times set, not the fit.
wave::LineTraces lobe_line(double V, const std::vector<std::size_t> &late, double late_by) {
  wave::LineTraces L;
  for (double t = 0; t < 8e-4; t += 1e-7) L.t.push_back(t);
  for (std::size_t k = 0; k <= 100; ++k) {
    const double z = 0.011 + 0.078 * k / 100.0;
    double arrival = 5e-5 / 2 + z / V;
    bool is_late = false;
    for (std::size_t j : late) is_late = is_late || j == k;
    // a late sphere: its first lobe far below the major-peak threshold, a full lobe later
    std::vector<double> u(L.t.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      const auto lobe = [&](double c) {
        const double x = (L.t[i] - c) / 2.5e-5;
        return std::fabs(x) < 1 ? 0.5 * (1 + std::cos(M_PI * x)) : 0.0;
      };
      u[i] = is_late ? 0.1 * lobe(arrival) + lobe(arrival + late_by) : lobe(arrival);
    }
    L.id.push_back(static_cast<long>(k));
    L.z.push_back(z);
    L.u.push_back(u);
  }
  return L;
}

TEST(Picking, LineSlopeLeavesOutMaximaOffTheLine) {
  const wave::RunInfo r = synthetic_run();
  std::vector<wave::Arrival> arrivals;
  // every sphere on the line: V to the sampling's precision, none left out
  wave::Velocity v = wave::line_slope(r, lobe_line(300, {}, 0), arrivals, 300);
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.V / 300, 1.0, 1e-4);
  EXPECT_EQ(v.points, 101);
  EXPECT_EQ(v.detail.find("left out"), std::string::npos) << v.detail;
  // seven neighbouring spheres whose maxima are a period (50 us) late, and one sphere's 0.3 ms late
  // (a stored 7 D rough RLP wave: seven spheres 0.9 ms late): left out, V as before
  arrivals.clear();
  v = wave::line_slope(r, lobe_line(300, {30, 31, 32, 33, 34, 35, 36}, 5e-5), arrivals, 300);
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.V / 300, 1.0, 1e-4);
  EXPECT_EQ(v.points, 94);
  EXPECT_NE(v.detail.find("7 left out"), std::string::npos) << v.detail;
  std::size_t off = 0;
  for (const auto &a : arrivals) off += !a.on_line;
  EXPECT_EQ(off, 7u);
  arrivals.clear();
  v = wave::line_slope(r, lobe_line(300, {50}, 3e-4), arrivals, 300);
  EXPECT_EQ(v.points, 100);
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_NEAR(v.V / 300, 1.0, 1e-4);
  // a maximum a fifth of a period off (within half a period) is the sphere's own, kept
  arrivals.clear();
  v = wave::line_slope(r, lobe_line(300, {50}, 1e-5), arrivals, 300);
  ASSERT_TRUE(v.ok) << v.why;
  EXPECT_EQ(v.points, 101);
  // more than a fifth of the spheres off the line: no answer, saying so
  std::vector<std::size_t> many;
  for (std::size_t k = 20; k < 45; ++k) many.push_back(k);
  arrivals.clear();
  v = wave::line_slope(r, lobe_line(300, many, 5e-5), arrivals, 300);
  EXPECT_FALSE(v.ok) << v.V;
  EXPECT_NE(v.why.find("25 more than half a period off the line"), std::string::npos) << v.why;
}

TEST(Spectrum, KnownTransforms) {
  // a cosine on a bin: |X_k0| = n/2
  const std::size_t n = 1024, k0 = 37;
  std::vector<double> y(n);
  for (std::size_t j = 0; j < n; ++j) y[j] = std::cos(2 * M_PI * k0 * j / n);
  const auto X = wave::real_fft(y, n);
  EXPECT_NEAR(std::abs(X[k0]), n / 2.0, 1e-9);
  EXPECT_NEAR(std::abs(X[k0 + 3]), 0.0, 1e-9);
  // a Gaussian: continuous transform sqrt(pi) s exp(-(pi s f)^2)
  const double dt = 1e-7, s = 5e-6, t0 = 1e-4;
  std::vector<double> g;
  for (double t = 0; t < 4e-4; t += dt) g.push_back(std::exp(-std::pow((t - t0) / s, 2)));
  const wave::Spectrum G = wave::amplitude_spectrum(g, dt, 8 * g.size());
  for (std::size_t k = 1; k < G.f.size() && G.f[k] < 1e5; k += 50)
    EXPECT_NEAR(G.amplitude[k], std::sqrt(M_PI) * s * std::exp(-std::pow(M_PI * s * G.f[k], 2)),
                1e-9 * s)
        << G.f[k];
  // correlation by FFT against the direct sum
  std::vector<double> a(200), b(200);
  for (int i = 0; i < 200; ++i)
    a[i] = std::sin(0.1 * i) * std::exp(-0.01 * i), b[i] = std::cos(0.07 * i);
  const auto c = wave::correlate(a, b);
  for (int k : {0, 5, 77, 199}) {
    double direct = 0;
    for (int i = 0; i + k < 200; ++i) direct += a[i] * b[i + k];
    EXPECT_NEAR(c[k], direct, 1e-9);
  }
}

TEST(Spectrum, CutoffOfAKnownLowPass) {
  // receiver = transmitter through an ideal first-order low pass |H| = 1 / sqrt(1 + (f/fc)^2): the
  // gain falls below 0.1 of its pass-band level where sqrt(1 + (f/fc)^2) = 10 sqrt(1 + (f_pb/fc)^2)
  wave::Spectrum T, R;
  const double fc = 3e4, f0 = 2e4;
  for (double f = 0; f <= 1e6; f += 100) {
    T.f.push_back(f), R.f.push_back(f);
    T.amplitude.push_back(1.0);
    R.amplitude.push_back(1.0 / std::sqrt(1 + std::pow(f / fc, 2)));
  }
  const wave::Gain g = wave::gain_factor(T, R, f0);
  ASSERT_TRUE(g.resolved) << g.why;
  const double pass =
      1.0 / std::sqrt(1 + std::pow(0.5 * f0 / fc, 2));  // median over [0.25 f0, 0.75 f0]
  EXPECT_NEAR(g.pass_band, pass, 1e-3);
  EXPECT_NEAR(g.cutoff, fc * std::sqrt(std::pow(1.0 / (0.1 * g.pass_band), 2) - 1), 100);
  // a flat gain has no cut-off in the band
  const wave::Gain flat = wave::gain_factor(T, T, f0);
  EXPECT_FALSE(flat.resolved);
}

TEST(Pulse, StartsAndEndsAtRest) {
  for (const char *shape : {"cosine", "hann"}) {
    wave::Pulse p;
    p.shape = shape;
    const double T = p.duration(), h = 1e-9;
    EXPECT_NEAR(p.X(0), 0.0, 1e-20);
    EXPECT_NEAR(p.X(T), 0.0, 1e-15 * p.A / 1e-8);
    EXPECT_NEAR((p.X(h) - p.X(0)) / h, 0.0, 1e-5);
    EXPECT_NEAR((p.X(T) - p.X(T - h)) / h, 0.0, 1e-5);
  }
  wave::Pulse p;
  EXPECT_NEAR(p.X(p.duration() / 2), 2 * p.A, 1e-20);  // 2A peak (paper: 20 nm)
  p.shape = "square";
  EXPECT_THROW(p.check(), std::invalid_argument);
}

}  // namespace

// sin(w t) against sin(w (t - tau)) over whole periods: the difference 2 sin(w tau / 2) cos(...)
// has RMS sqrt(2) |sin(w tau / 2)| and peak 2 |sin(w tau / 2)| of the unit reference peak; records
// of the other signal at a different spacing are interpolated (error O(h^2), far below the 1e-3
// held here).
TEST(SignalDifference, DelayedSineAgainstItsAnalyticDifference) {
  const double w = 2 * M_PI * 2e4, tau = 1e-6;
  wave::Series ref, other;
  for (int i = 0; i <= 4000; ++i) {
    ref.t.push_back(i * 2.5e-8);
    ref.y.push_back(std::sin(w * ref.t.back()));
  }
  for (int i = 0; i <= 7000; ++i) {
    other.t.push_back(i * 1.5e-8);
    other.y.push_back(std::sin(w * (other.t.back() - tau)));
  }
  const wave::SignalDifference d = wave::signal_difference(ref, other);
  const double s = std::fabs(std::sin(w * tau / 2));
  EXPECT_NEAR(d.rms, std::sqrt(2.0) * s, 1e-3 * s);
  EXPECT_NEAR(d.max, 2 * s, 1e-3 * s);
  EXPECT_EQ(d.points, 4001u);
  const wave::SignalDifference same = wave::signal_difference(ref, ref);
  EXPECT_LT(same.rms, 1e-15);
  wave::Series late{{1.0, 2.0}, {0.0, 1.0}};
  EXPECT_THROW(wave::signal_difference(ref, late), std::runtime_error);
}

namespace {

// Work of a wall with X = A (1 - cos w t) against a force F = F0 sin(w2 t) that is no function of X
// (for F linear in X the trapezoid rule would already be exact): W = -integral F dX has the closed
// form
//   W(t) = -F0 A w / 2 [sin((w2 - w) t) / (w2 - w) - sin((w2 + w) t) / (w2 + w)].
// The piecewise-cubic rule is 4th order: halving the spacing divides the error by about 16 (held at
// > 10), and at 100 records per period it is below 1e-5 of F0 A (measured 1.9e-6; the trapezoid
// rule's error, about (w2 h)^2 / 12 ~ 1e-3, would fail both).
double wall_work_error(int records_per_period) {
  const double w = 2 * M_PI * 2e4, w2 = 1.7 * w, A = 1e-8, F0 = 0.3,
               h = 2 * M_PI / w / records_per_period;
  std::vector<wave::WallRecord> r;
  for (int i = 1; i <= 2 * records_per_period; ++i) {
    const double t = i * h;
    r.push_back({t, A * (1 - std::cos(w * t)), F0 * std::sin(w2 * t)});
  }
  const wave::Series W = wave::wall_work(r, true);  // starts at t = 0, W = 0
  double worst = 0;
  for (std::size_t i = 0; i < W.t.size(); ++i) {
    const double t = W.t[i];
    const double exact =
        -F0 * A * w / 2 * (std::sin((w2 - w) * t) / (w2 - w) - std::sin((w2 + w) * t) / (w2 + w));
    worst = std::fmax(worst, std::fabs(W.y[i] - exact));
  }
  return worst / (F0 * A);
}

TEST(EnergyBalance, WallWorkAgainstClosedForm) {
  const double coarse = wall_work_error(100), fine = wall_work_error(200);
  EXPECT_LT(coarse, 1e-5);
  EXPECT_GT(coarse / fine, 10.0);
  EXPECT_THROW(wave::wall_work({{1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, false),
               std::invalid_argument);
}

// The incremental tangential spring stores integral F dF / k_T. With F = F1 sin(w t) and k_T = k0
// (1 + a sin(w t)), u = sin(w t): E = F1^2 / k0 [u / a - ln(1 + a u) / a^2], while F^2 / (2 k_T)
// would differ at first order in a. A contact that opens is counted as released with the energy it
// held.
TEST(EnergyBalance, TangentialAccountFollowsTheIncrementalSpring) {
  const double w = 2 * M_PI * 2e4, F1 = 0.01, k0 = 1e6, a = 0.3, h = 2 * M_PI / w / 400;
  wave::TangentialAccount account;
  double worst = 0;
  for (int i = 0; i <= 100; ++i) {  // a quarter period: u from 0 to 1
    const double u = std::sin(w * i * h);
    account.advance({{7, F1 * F1 * u * u, k0 * (1 + a * u)}});
    const double exact = F1 * F1 / k0 * (u / a - std::log(1 + a * u) / (a * a));
    worst = std::fmax(worst, std::fabs(account.stored() - exact));
  }
  const double scale = F1 * F1 / (2 * k0);
  EXPECT_LT(worst, 1e-4 * scale);
  const double held = account.stored();
  account.advance({{8, 0.0, k0}});
  EXPECT_DOUBLE_EQ(account.released(), held);
  EXPECT_EQ(account.closed(), 1);
  EXPECT_EQ(account.opened(), 1);
  EXPECT_THROW(account.advance({{9, 1.0, k0}, {9, 1.0, k0}}), std::invalid_argument);
  EXPECT_THROW(account.advance({{9, 1.0, 0.0}}), std::invalid_argument);
}

TEST(EnergyBalance, KineticEnergyOfASpinningSphere) {
  const double v[3] = {1, 2, 2}, omega[3] = {0, 0, 2};
  // 1/2 m v^2 = 9, 1/2 (2/5 m r^2) omega^2 = 0.4
  EXPECT_DOUBLE_EQ(wave::sphere_kinetic_energy(2.0, 0.5, v, omega), 9.4);
}

// The layer chain's dispersion (docs/wave_analytic.md, "Dispersion"): its acoustic branch starts at
// the long-wave velocity (the static moment balance of fcc_long_wave, derived separately), the P-wave
// chain is the monatomic chain w = 2 sqrt(K_z/m) sin(qh/2) (phase velocity at the zone edge
// 2/pi of the long-wave one, group velocity 0), and phase and group velocity fall with frequency.
TEST(FccDispersion, LongWaveLimitAndMonatomicPChain) {
  const wave::Material m = paper_material(1e-6);
  const wave::FccChain k = wave::fcc_chain(m, 1e5, 200);
  const wave::LongWave lw = wave::fcc_long_wave(k);
  const wave::Dispersion low = wave::fcc_dispersion(k, true, 10.0);  // 10 Hz: wavelength 40 m
  EXPECT_NEAR(low.phase / lw.V_S, 1.0, 1e-6);
  EXPECT_NEAR(low.group / lw.V_S, 1.0, 1e-6);
  const wave::Dispersion p_low = wave::fcc_dispersion(k, false, 10.0);
  EXPECT_NEAR(p_low.phase / lw.V_P, 1.0, 1e-6);
  const double h = k.geometry.h, w_edge = 2.0 * std::sqrt(k.K_z / k.m);
  EXPECT_NEAR(wave::fcc_dispersion(k, false, 1.0).f_max, w_edge / (2 * M_PI), 1e-9 * w_edge);
  // at half the top frequency: sin(qh/2) = 1/2, qh = pi/3
  const wave::Dispersion half = wave::fcc_dispersion(k, false, 0.25 * w_edge / M_PI);
  EXPECT_NEAR(half.q * h, M_PI / 3, 1e-9);
  EXPECT_NEAR(half.group, w_edge * h / 2 * std::cos(M_PI / 6), 1e-5 * half.group);
  double last_phase = lw.V_S, last_group = lw.V_S;
  for (double fraction : {0.2, 0.4, 0.6, 0.8}) {
    const double f = fraction * low.f_max;
    const wave::Dispersion d = wave::fcc_dispersion(k, true, f);
    ASSERT_TRUE(std::isfinite(d.phase)) << f;
    EXPECT_LT(d.phase, last_phase);
    EXPECT_LT(d.group, last_group);
    EXPECT_LT(d.group, d.phase);  // normal dispersion
    last_phase = d.phase;
    last_group = d.group;
  }
  EXPECT_TRUE(std::isnan(wave::fcc_dispersion(k, true, 2.0 * low.f_max).phase));  // no wave
}

// Phase velocity from traces: a synthetic wave u(z, t) = g(t - z / c) of known c (and a dispersive
// one with a known q at f) gives c back; its reflection, outside the window, does not matter.
TEST(PhaseVelocity, RecoversAKnownPhaseVelocity) {
  const double c = 500.0, f = 2e4, H = 0.2, T = 1.0 / f, dt = 2e-7;
  std::vector<double> t, z;
  for (double tt = 0; tt < 2.5 * H / c; tt += dt) t.push_back(tt);
  std::vector<std::vector<double>> u;
  const auto pulse = [&](double s) {  // the paper's pulse: A (1 - cos 2 pi f s) over one period
    return (s > 0 && s < T) ? 1e-8 * (1 - std::cos(2 * M_PI * f * s)) : 0.0;
  };
  for (double zz = 0.002; zz < H; zz += 0.002) {
    z.push_back(zz);
    std::vector<double> trace;
    for (double tt : t) trace.push_back(pulse(tt - zz / c) + 0.7 * pulse(tt - (2 * H - zz) / c));
    u.push_back(trace);
  }
  const wave::PhaseVelocity p = wave::phase_velocity(t, z, u, f, H, c, T, 0.005);
  ASSERT_TRUE(p.why.empty()) << p.why;
  EXPECT_NEAR(p.V / c, 1.0, 1e-3);
  EXPECT_GT(p.spheres, 20);
  EXPECT_GT(p.r2, 0.9999);
}

}  // namespace

// The re-seating's step rules against their definitions: half the critical step capped at tau / 20,
// and the first rule, a third capped at tau / 40 (the paper-scale RDP S_q = 0.5 um state at 0.1 MPa
// has dt_crit = 1.70e-6 s: 8.5e-7 s and 5e-7 s); an unknown rule is refused by name.
TEST(ReseatStep, RulesAsDefined) {
  const double tau = 2e-5;
  EXPECT_DOUBLE_EQ(wave::reseat_step("half_critical", tau, 1.70e-6, 1.19e-6), 8.5e-7);
  EXPECT_DOUBLE_EQ(wave::reseat_step("damping", tau, 1.70e-6, 1.19e-6), 5e-7);
  EXPECT_DOUBLE_EQ(wave::reseat_step("half_critical", tau, 1e-5, 7e-6), 1e-6);
  EXPECT_DOUBLE_EQ(wave::reseat_step("damping", tau, 9e-7, 6.3e-7), 3e-7);
  // "wave": the wave's 0.7 of the critical step (8.4e-7 of 1.2e-6 s), capped at tau / 20, and not
  // below half the critical step when the wave's step is finer
  EXPECT_DOUBLE_EQ(wave::reseat_step("wave", tau, 1.2e-6, 8.4e-7), 8.4e-7);
  EXPECT_DOUBLE_EQ(wave::reseat_step("wave", tau, 1.70e-6, 1.19e-6), 1e-6);
  EXPECT_DOUBLE_EQ(wave::reseat_step("wave", tau, 1.2e-6, 2e-8), 6e-7);
  EXPECT_TRUE(wave::is_reseat_rule("damping"));
  EXPECT_TRUE(wave::is_reseat_rule("wave"));
  EXPECT_FALSE(wave::is_reseat_rule("fast"));
  EXPECT_THROW(wave::reseat_step("fast", tau, 1e-6, 7e-7), std::invalid_argument);
}
