#pragma once
// Draws one virtual worker of a study's population: sex, stature and mass, a strength z-score per
// joint action and a fatigue resistance m per muscle group. Each quantity has its own counter-based
// stream (distributions/worker_stream.hpp) keyed by (seed, worker, variable), where the variable id
// names the quantity itself (the strength action or muscle group, not its position in the study
// file), so adding, removing or reordering joints never shifts the others' draws.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "distributions/bivariate_normal.hpp"
#include "distributions/inverse_normal_cdf_lanes.hpp"
#include "distributions/philox_lanes.hpp"
#include "distributions/truncated_normal.hpp"
#include "distributions/worker_stream.hpp"
#include "models/sex.hpp"
#include "studies/static_task_model.hpp"
#include "studies/study.hpp"

namespace ergopop::studies {

// Stream variable ids. Strength and resistance ids are offset by the action / group enum value.
inline constexpr std::uint32_t kSexVariable = 1;
inline constexpr std::uint32_t kAnthropometryVariable = 2;
inline constexpr std::uint32_t kStrengthVariableBase = 0x100;
inline constexpr std::uint32_t kResistanceVariableBase = 0x200;

struct WorkerDraws {
  models::Sex sex = models::Sex::male;
  double stature_m = 0.0;
  double mass_kg = 0.0;
  std::array<double, kMaxReportedJoints> strength_z{};      // per action slot
  std::array<double, kMaxReportedJoints> resistance_min{};  // per group slot
};

// Consecutive workers drawn together by draw_batch, as a structure of arrays (lane l is worker
// first + l) so that the per-joint evaluation runs across the lanes: one eight-lane Philox call
// (distributions/philox_lanes.hpp) and one eight-lane normal transform
// (distributions/inverse_normal_cdf_lanes.hpp) per sampled strength or resistance variable serve them all.
inline constexpr std::size_t kWorkerBatch = distributions::kPhiloxLanes;
using distributions::DoubleLanes;

struct WorkerBatch {
  std::array<models::Sex, kWorkerBatch> sex{};
  DoubleLanes stature_m{};
  DoubleLanes mass_kg{};
  std::array<DoubleLanes, kMaxReportedJoints> strength_z{};      // [action slot][lane]
  std::array<DoubleLanes, kMaxReportedJoints> resistance_min{};  // [group slot][lane]

  [[nodiscard]] WorkerDraws worker(std::size_t lane) const noexcept {
    WorkerDraws w;
    w.sex = sex[lane];
    w.stature_m = stature_m[lane];
    w.mass_kg = mass_kg[lane];
    for (std::size_t k = 0; k < kMaxReportedJoints; ++k) {
      w.strength_z[k] = strength_z[k][lane];
      w.resistance_min[k] = resistance_min[k][lane];
    }
    return w;
  }
};

class WorkerSampler {
 public:
  WorkerSampler(const Study& study, const StaticTaskModel& model);

  // Allocation-free; the same (seed, worker) always gives the same draws.
  void draw(std::uint64_t worker, WorkerDraws& out) const noexcept {
    draw_body(worker, out);
    for (std::size_t a = 0; a < action_variables_.size(); ++a) {
      distributions::WorkerStream stream(seed_, worker, action_variables_[a]);
      out.strength_z[a] = distributions::inverse_normal_cdf(stream.uniform01());
    }
    for (std::size_t g = 0; g < resistance_.size(); ++g) {
      distributions::WorkerStream stream(seed_, worker, group_variables_[g]);
      const ResistanceLaw& law = resistance_[g];
      out.resistance_min[g] = law.spread ? law.spread->sample(stream) : law.constant_min;
    }
  }

  // Workers first … first + kWorkerBatch − 1, bitwise as draw() gives each: a strength z-score or a
  // fatigue resistance is the first draw of its (seed, worker, variable) stream, word 0 of Philox
  // block 0, here computed for the batch's workers in one eight-lane call. Allocation-free.
  void draw_batch(std::uint64_t first, WorkerBatch& out) const noexcept {
    for (std::size_t l = 0; l < kWorkerBatch; ++l) {
      WorkerDraws body;
      draw_body(first + l, body);
      out.sex[l] = body.sex;
      out.stature_m[l] = body.stature_m;
      out.mass_kg[l] = body.mass_kg;
    }
    DoubleLanes u;
    for (std::size_t a = 0; a < action_variables_.size(); ++a) {
      first_uniforms(first, action_variables_[a], u);
      distributions::inverse_normal_cdf_lanes(u, out.strength_z[a]);
    }
    for (std::size_t g = 0; g < resistance_.size(); ++g) {
      const ResistanceLaw& law = resistance_[g];
      if (!law.spread) {
        out.resistance_min[g].fill(law.constant_min);
        continue;
      }
      first_uniforms(first, group_variables_[g], u);
      law.spread->quantiles(u, out.resistance_min[g]);
    }
  }

 private:
  static constexpr int kHalfBits = 32;
  static constexpr double kTwoToMinus32 = 1.0 / 4294967296.0;

  // WorkerStream's uniform of a 32-bit word, (w + 1/2)·2^−32 (distributions/worker_stream.hpp).
  static double uniform_of(std::uint32_t word) noexcept {
    return (static_cast<double>(word) + 0.5) * kTwoToMinus32;
  }

  // The first uniform of the streams (seed, first + l, variable): word 0 of Philox block 0 in
  // WorkerStream's layout, counter {block, variable, worker low, worker high}, key {seed low, seed high}.
  void first_uniforms(std::uint64_t first, std::uint32_t variable, DoubleLanes& u) const noexcept {
    distributions::PhiloxLanes lanes;
    for (std::size_t l = 0; l < kWorkerBatch; ++l) {
      const std::uint64_t worker = first + l;
      lanes.w1[l] = variable;
      lanes.w2[l] = static_cast<std::uint32_t>(worker);
      lanes.w3[l] = static_cast<std::uint32_t>(worker >> kHalfBits);
    }
    distributions::philox4x32_10(lanes, static_cast<std::uint32_t>(seed_),
                                 static_cast<std::uint32_t>(seed_ >> kHalfBits));
    for (std::size_t l = 0; l < kWorkerBatch; ++l) u[l] = uniform_of(lanes.w0[l]);
  }

  // Sex, stature and mass.
  void draw_body(std::uint64_t worker, WorkerDraws& out) const noexcept {
    using distributions::WorkerStream;
    out.sex = models::Sex::male;
    if (female_fraction_ > 0.0) {
      WorkerStream sex_stream(seed_, worker, kSexVariable);
      if (sex_stream.uniform01() < female_fraction_) out.sex = models::Sex::female;
    }
    const SexLaw& law = sex_laws_[models::sex_index(out.sex)];
    if (law.fixed) {
      out.stature_m = law.stature_m;
      out.mass_kg = law.mass_kg;
    } else {
      WorkerStream body_stream(seed_, worker, kAnthropometryVariable);
      const distributions::BivariateSample s = law.stature_log_mass.sample(body_stream);
      out.stature_m = s.x;
      out.mass_kg = std::exp(s.y);
    }
  }

  struct SexLaw {
    bool fixed = true;
    double stature_m = 0.0;
    double mass_kg = 0.0;
    distributions::BivariateNormal stature_log_mass{0.0, 1.0, 0.0, 1.0, 0.0};  // (H [m], ln M [ln kg])
  };
  std::uint64_t seed_;
  double female_fraction_;
  std::array<SexLaw, models::kSexCount> sex_laws_;
  std::vector<std::uint32_t> action_variables_;
  std::vector<std::uint32_t> group_variables_;
  struct ResistanceLaw {
    double constant_min = 0.0;                             // used when the law has no spread (SD 0)
    std::optional<distributions::TruncatedNormal> spread;  // the truncated normal otherwise
  };
  std::vector<ResistanceLaw> resistance_;
};

}  // namespace ergopop::studies
