// Unit tier: the rough law alone (contact_models/rough_law.h), against closed forms and the paper.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "rough_law.h"
#include "study/manifest.h"
#include "study/material_source.h"

namespace {

// The paper's material (studies/paper.toml: G_p = 25 GPa, nu_p = 0.2, D = 2.54 mm).
const rough::Material paper = study::material_of_study(study::paper_study(), 0.0);
const double G_p = paper.G_p, nu_p = paper.nu_p, D = paper.D;
const double E_p = 2.0 * G_p * (1.0 + nu_p);
const double E_star = rough::effective_modulus(E_p, nu_p, E_p, nu_p);
const double R_pair = rough::effective_radius(D / 2, D / 2);
const double R_wall = rough::effective_radius(D / 2);

double rel(double a, double b) {
  return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300);
}

const std::vector<double> roughnesses = {0.1e-6, 0.5e-6, 1e-6 * std::sqrt(2.0), 2e-6};

TEST(RoughLawGeometry, EffectiveQuantitiesFollowEq1) {
  EXPECT_NEAR(E_star, E_p / (2.0 * (1.0 - nu_p * nu_p)), 1e-6);
  EXPECT_DOUBLE_EQ(R_pair, D / 4);
  EXPECT_DOUBLE_EQ(R_wall, D / 2);  // R = infinity for a wall
  EXPECT_DOUBLE_EQ(rough::combined_roughness(3e-7, 4e-7), 5e-7);
}

// Continuity of N and dN/d(delta) at delta_T1 and delta_T2 (the constraint Eqs. 11-12 encode).
TEST(RoughLawStages, ForceAndTangentStiffnessAreContinuousAtBothThresholds) {
  for (double S_q : roughnesses)
    for (double R : {R_pair, R_wall}) {
      const rough::Stages s = rough::paper_stages(S_q);
      for (double boundary : {s.delta_T1, s.delta_T2}) {
        const rough::NormalContact below =
            rough::normal_contact(s, E_star, R, std::nextafter(boundary, 0.0));
        const rough::NormalContact at = rough::normal_contact(s, E_star, R, boundary);
        ASSERT_NE(below.stage, at.stage) << "boundary must separate two stages";
        EXPECT_LT(rel(below.N, at.N), 1e-12) << "S_q=" << S_q << " boundary=" << boundary;
        EXPECT_LT(rel(below.k_N, at.k_N), 1e-12) << "S_q=" << S_q << " boundary=" << boundary;
      }
      EXPECT_LT(rel(rough::normal_contact(s, E_star, R, s.delta_T1).N, rough::N_T1(s, E_star, R)),
                1e-12);
      EXPECT_LT(rel(rough::normal_contact(s, E_star, R, s.delta_T2).N, rough::N_T2(s, E_star, R)),
                1e-12);
    }
}

TEST(RoughLawStages, ThresholdForcesFollowEqs3And4) {
  const double S_q = 1e-6 * std::sqrt(2.0);  // two surfaces of 1 um
  const rough::Stages s = rough::paper_stages(S_q);
  const double N_T1 = S_q * E_star * std::sqrt(2.0 * R_pair * S_q);
  EXPECT_LT(rel(rough::N_T1(s, E_star, R_pair), N_T1), 1e-14);
  EXPECT_LT(rel(rough::N_T2(s, E_star, R_pair), 100.0 * N_T1), 1e-14);
}

// The paper's k_N-N power coefficients 0.614, 0.368 and 1/3 (below Eq. 14), measured from the law
// between two points inside each stage; the paper quotes three decimals, hence 5e-4.
TEST(RoughLawStages, PowerCoefficientsOfTangentStiffnessMatchThePaper) {
  for (double S_q : roughnesses) {
    const rough::Stages s = rough::paper_stages(S_q);
    const auto slope = [&](double d1, double d2) {
      const rough::NormalContact a = rough::normal_contact(s, E_star, R_pair, d1);
      const rough::NormalContact b = rough::normal_contact(s, E_star, R_pair, d2);
      EXPECT_EQ(a.stage, b.stage);
      return std::log(b.k_N / a.k_N) / std::log(b.N / a.N);
    };
    EXPECT_NEAR(slope(0.2 * s.delta_T1, 0.8 * s.delta_T1), 0.614, 5e-4);
    EXPECT_NEAR(slope(1.5 * s.delta_T1, 0.7 * s.delta_T2), 0.368, 5e-4);
    EXPECT_NEAR(slope(1.2 * s.delta_T2, 5.0 * s.delta_T2), 1.0 / 3.0, 1e-12);
  }
}

// S_q = 0 is Hertz, Eqs. 1-2, to rounding (a few ulp: the law writes delta^1.5 as
// delta*sqrt(delta)).
TEST(RoughLawSmooth, ZeroRoughnessIsHertz) {
  const rough::Stages s = rough::paper_stages(0.0);
  EXPECT_TRUE(s.smooth);
  for (double delta = 1e-10; delta < 1e-4; delta *= 1.7) {
    const rough::NormalContact c = rough::normal_contact(s, E_star, R_pair, delta);
    const double N_hertz = 4.0 / 3.0 * E_star * std::sqrt(R_pair) * std::pow(delta, 1.5);   // Eq. 1
    const double k_hertz = std::cbrt(6.0 * E_star * E_star * R_pair) * std::cbrt(N_hertz);  // Eq. 2
    EXPECT_EQ(c.stage, rough::Stage::hertzian);
    EXPECT_LT(rel(c.N, N_hertz), 4e-16);
    EXPECT_LT(rel(c.k_N, k_hertz), 1e-14);
  }
}

TEST(RoughLawInverse, OverlapAtInvertsTheForceLawInEveryStage) {
  for (double S_q : roughnesses)
    for (const rough::Stages &s :
         {rough::paper_stages(S_q), rough::cavarretta_stages(S_q, 0.7 * S_q),
          rough::paper_stages(0.0)}) {
      int seen[4] = {0, 0, 0, 0};
      for (double delta = 1e-3 * std::fmax(s.delta_T1, 1e-9);
           delta < 1e3 * std::fmax(s.delta_T2, 1e-9); delta *= 1.3) {
        const rough::NormalContact c = rough::normal_contact(s, E_star, R_pair, delta);
        ++seen[static_cast<int>(c.stage)];
        EXPECT_LT(rel(rough::overlap_at(s, E_star, R_pair, c.N), delta), 1e-12)
            << "delta=" << delta;
      }
      if (!s.smooth) {
        EXPECT_GT(seen[static_cast<int>(rough::Stage::transitional)], 0);
      }
      EXPECT_GT(seen[static_cast<int>(rough::Stage::hertzian)], 0);
    }
}

// The elastic energy is the integral of N: its derivative (central difference) gives N back.
TEST(RoughLawEnergy, EnergyDerivativeIsTheForce) {
  const rough::Stages s = rough::paper_stages(1e-6);
  for (double delta : {0.3 * s.delta_T1, 0.99 * s.delta_T1, 1.01 * s.delta_T1, 0.5 * s.delta_T2,
                       1.01 * s.delta_T2, 10 * s.delta_T2}) {
    const double h = 1e-5 * delta;
    const double dW = (rough::elastic_energy(s, E_star, R_pair, delta + h) -
                       rough::elastic_energy(s, E_star, R_pair, delta - h)) /
                      (2 * h);
    EXPECT_LT(rel(dW, rough::normal_contact(s, E_star, R_pair, delta).N), 1e-7)
        << "delta=" << delta;
  }
  const rough::Stages smooth = rough::paper_stages(0.0);
  const double delta = 1e-6;
  EXPECT_LT(rel(rough::elastic_energy(smooth, E_star, R_pair, delta),
                8.0 / 15.0 * E_star * std::sqrt(R_pair) * std::pow(delta, 2.5)),
            1e-14);
}

// The Cavarretta reduction: delta_1 = 0, N_T1 = delta_T1 = 0, Hertz offset by delta_2 above N_T2.
TEST(RoughLawCavarretta, ReducesToTransitionalThenOffsetHertz) {
  const double S_q = 1e-6, delta_2 = rough::cavarretta_delta_2(1e-3, 1e9, E_star);  // Eq. 8
  EXPECT_LT(rel(delta_2, 1e-3 * std::pow(0.75 * M_PI * 1e9 / E_star, 2)), 1e-14);
  const rough::Stages s = rough::cavarretta_stages(S_q, delta_2);
  EXPECT_EQ(s.delta_T1, 0.0);
  EXPECT_EQ(s.n_T1, 0.0);
  EXPECT_EQ(rough::normal_contact(s, E_star, R_pair, 0.5 * s.delta_T2).stage,
            rough::Stage::transitional);
  const rough::NormalContact below =
      rough::normal_contact(s, E_star, R_pair, std::nextafter(s.delta_T2, 0.0));
  const rough::NormalContact at = rough::normal_contact(s, E_star, R_pair, s.delta_T2);
  EXPECT_LT(rel(below.N, at.N), 1e-12);
  EXPECT_LT(rel(below.k_N, at.k_N), 1e-12);
  const double delta = 3 * s.delta_T2;
  EXPECT_LT(rel(rough::normal_contact(s, E_star, R_pair, delta).N,
                4.0 / 3.0 * E_star * std::sqrt(R_pair) * std::pow(delta - delta_2, 1.5)),
            1e-13);
  // The same reduction through the general constructor with delta_1 = 0 and no asperity stage.
  EXPECT_THROW(rough::make_stages(S_q, 0.1 * S_q, delta_2, false), std::invalid_argument);
}

// Fig. 2 (not in our copy): a_rough/a_smooth of the law against Yimsiri & Soga (Eq. 14) for alpha
// in [0.01, 5]. Measured: the largest relative difference is 2.30 % (at alpha = 1.79); the paper
// calls the agreement good. Held at 2.5 %; the law must also stay above 1 (roughness widens the
// contact).
TEST(RoughLawFigure2, ContactRadiusRatioAgreesWithYimsiriSoga) {
  double worst = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double alpha = 0.01 * std::pow(500.0, i / 400.0);
    const double a_ratio =
        rough::contact_radius_ratio(alpha, rough::default_delta_1_coefficient,
                                    rough::default_delta_2_coefficient, E_star, R_pair, 1.0);
    const double ys = rough::yimsiri_soga_radius_ratio(alpha);
    worst = std::fmax(worst, std::fabs(a_ratio - ys) / ys);
    EXPECT_GT(a_ratio, 1.0);
  }
  EXPECT_LT(worst, 0.025);
  EXPECT_GT(worst, 0.015);  // the measured 2.3 %: a much better fit would mean the law changed
  // scale-free: another force, modulus and radius give the same ratio
  const double a = rough::contact_radius_ratio(1.79, 0.82, 1.24, E_star, R_pair, 1.0);
  EXPECT_NEAR(rough::contact_radius_ratio(1.79, 0.82, 1.24, 3 * E_star, 0.1 * R_pair, 250.0), a,
              1e-12 * a);
}

TEST(RoughLawTangential, Eq15AndItsTwoMaterialForm) {
  EXPECT_DOUBLE_EQ(rough::tangential_stiffness_ratio(0.2), 2.0 * 0.8 / 1.8);
  EXPECT_LT(rel(rough::tangential_stiffness_ratio(E_p, nu_p, E_p, nu_p),
                rough::tangential_stiffness_ratio(nu_p)),
            1e-14);
  // Hertz tangent 2E* sqrt(R delta) times Eq. 15 equals Mindlin's 8G* sqrt(R delta) for one
  // material.
  const double G_star = 1.0 / (2.0 * (2.0 - nu_p) / G_p);
  EXPECT_LT(rel(rough::tangential_stiffness_ratio(nu_p) * 2.0 * E_star, 8.0 * G_star), 1e-14);
}

TEST(RoughLawInput, RejectsImpossibleParameters) {
  EXPECT_THROW(rough::paper_stages(-1e-6), std::invalid_argument);
  EXPECT_THROW(rough::paper_stages(NAN), std::invalid_argument);
  EXPECT_THROW(rough::paper_stages(1e-6, -0.1), std::invalid_argument);
  EXPECT_THROW(rough::overlap_at(rough::paper_stages(1e-6), E_star, R_pair, -1.0),
               std::invalid_argument);
  EXPECT_EQ(rough::normal_contact(rough::paper_stages(1e-6), E_star, R_pair, -1e-9).N, 0.0);
}

}  // namespace

namespace {

// The per-contact memo (normal_contact_memo) must give the law to rounding along any path: small
// steps (series path), jumps (re-reference), and stage changes.
TEST(RoughLawMemo, MemoisedForceEqualsTheLawAlongAPath) {
  for (const rough::Stages &s : {rough::paper_stages(1e-6), rough::cavarretta_stages(1e-6, 1e-6),
                                 rough::paper_stages(0.0)}) {
    const double scale = E_star * std::sqrt(R_pair);
    double memo[rough::memo_size] = {0, 0, 0, 0};
    int series = 0, exact = 0;
    double delta = 0.05 * std::fmax(s.delta_T1, 1e-8);
    for (int i = 0; i < 20000; ++i) {
      // Mostly tiny moves (a wave), every 500 steps a jump of a few per cent (re-reference).
      delta *= (i % 500 == 0) ? 1.05 : 1.0 + 2e-6 * std::sin(0.01 * i);
      const double before = memo[rough::memo_x_ref];
      const rough::NormalContact m = rough::normal_contact_memo(s, scale, delta, memo);
      const rough::NormalContact d = rough::normal_contact_scaled(s, scale, delta);
      (memo[rough::memo_x_ref] == before ? series : exact)++;
      ASSERT_EQ(m.stage, d.stage);
      // The exact path itself rounds at about |m ln r| eps ~ 1e-15; the series adds less than
      // 1e-16.
      ASSERT_LT(rel(m.N, d.N), 1e-14) << "delta=" << delta;
      ASSERT_LT(rel(m.k_N, d.k_N), 1e-14) << "delta=" << delta;
    }
    if (!s.smooth) {
      EXPECT_GT(series, 10 * exact);  // the series path is the common one
    }
  }
}

}  // namespace

// law.model = "rough/cavarretta" in a study file: the one Material gives the Cavarretta stages for
// sphere-sphere and sphere-wall contacts (delta_2 the same for both, as the LIGGGHTS model builds
// them), records them in manifests and reads them back; the paper's law is untouched.
TEST(MaterialLaw, StudyFileSelectsTheCavarrettaLaw) {
  const rough::Material cav =
      study::material_of_study(
          (std::filesystem::path(study::paper_study()).parent_path() / "cavarretta.toml").string(), 1e-6);
  ASSERT_TRUE(cav.cavarretta);
  EXPECT_STREQ(cav.normal_model(), "rough/cavarretta");
  EXPECT_DOUBLE_EQ(cav.cavarretta_delta_2, 1.7536e-6);
  const double S_q_star = std::sqrt(2.0) * 1e-6;
  const rough::Stages pair = cav.stages_pair(), expected = rough::cavarretta_stages(S_q_star, 1.7536e-6);
  EXPECT_DOUBLE_EQ(pair.delta_T2, expected.delta_T2);
  EXPECT_DOUBLE_EQ(pair.b, expected.b);
  EXPECT_EQ(pair.delta_1, 0.0);
  EXPECT_EQ(pair.n_T1, 0.0);
  EXPECT_FALSE(pair.has_asperity_stage);
  // Eq. 9 with delta_1 = 0: delta_T2 = (3/4 N_T2 / (E* sqrt R*))^(2/3) + delta_2, N_T2 = 100 N_T1
  const double n_T2 = 100.0 * S_q_star * std::sqrt(2.0 * S_q_star);  // Eqs. 3-4 / (E* sqrt R*)
  EXPECT_NEAR(pair.delta_T2, std::pow(0.75 * n_T2, 2.0 / 3.0) + 1.7536e-6, 1e-18);
  EXPECT_DOUBLE_EQ(cav.stages_wall().delta_2, 1.7536e-6);  // walls: same delta_2 (S_q* alike here)
  const rough::Material smooth_paper = study::material_of_study(study::paper_study(), 1e-6);
  EXPECT_FALSE(smooth_paper.cavarretta);
  EXPECT_STREQ(smooth_paper.normal_model(), "rough");
  EXPECT_DOUBLE_EQ(smooth_paper.stages_pair().delta_1, 0.82 * S_q_star);
  // the manifest keeps the law and gives it back
  toml::table t{{"material", study::material_table(cav)},
                {"particles", toml::table{{"diameter", cav.D}, {"roughness", cav.S_q}}},
                {"walls", toml::table{{"roughness", cav.S_q_wall}}},
                {"law", study::law_table(cav)}};
  const rough::Material back = study::read_material(t, "test manifest");
  EXPECT_TRUE(back.cavarretta);
  EXPECT_DOUBLE_EQ(back.cavarretta_delta_2, cav.cavarretta_delta_2);
  EXPECT_EQ(study::law_table(smooth_paper).size(), 2u);  // the paper's law: the table it always had
}
