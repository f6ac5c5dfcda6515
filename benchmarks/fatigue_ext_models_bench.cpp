// Cost of one worker's capacity curve under a work-rest schedule ("drill 30 s at the shoulder's
// f = 0.3047, rest 10 s"), for the closed-form Ma recovery model and the CVODE-based models, as a function
// of the schedule's length (cycles). The model instance is built once, as the engine would per thread.
#include <array>
#include <vector>

#include <benchmark/benchmark.h>

#include "models/fatigue_model.hpp"
#include "models/ma_ode_model.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/three_compartment_model.hpp"
#include "models/work_rest_cycle.hpp"

namespace {

using ergopop::models::FatigueModel;

constexpr double kShoulderResistanceMin = 0.7562;  // the paper's shoulder group, minutes
constexpr double kShoulderDrillingLoad = 0.3047;   // docs/sources.md, "The drilling case"
constexpr double kWorkS = 30.0;
constexpr double kRestS = 10.0;

void run(benchmark::State& state, const FatigueModel& model) {
  const auto cycles = static_cast<std::size_t>(state.range(0));
  const auto history = ergopop::models::work_rest_cycles(kWorkS, kShoulderDrillingLoad, kRestS, cycles);
  const double end_s = static_cast<double>(cycles) * (kWorkS + kRestS);
  const std::array times{0.25 * end_s, 0.5 * end_s, end_s};
  std::array<double, 3> out{};
  for (auto _ : state) {
    model.capacity(history, times, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(history.size()));  // segments
}

void BM_MaRecoveryClosedForm(benchmark::State& state) {
  run(state, ergopop::models::MaRecoveryModel(kShoulderResistanceMin));
}
void BM_MaOde(benchmark::State& state) { run(state, ergopop::models::MaOdeModel(kShoulderResistanceMin)); }
void BM_ThreeCompartmentR(benchmark::State& state) {
  using ergopop::models::ThreeCompartmentModel;
  run(state, ThreeCompartmentModel(ergopop::models::three_compartment_parameters(
                                       ergopop::models::ThreeCompartmentRegion::shoulder),
                                   ThreeCompartmentModel::Variant::rest_multiplier));
}

// 15 cycles = 10 minutes, 900 cycles = 10 hours.
BENCHMARK(BM_MaRecoveryClosedForm)->Arg(15)->Arg(900);
BENCHMARK(BM_MaOde)->Arg(15)->Arg(900)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreeCompartmentR)->Arg(15)->Arg(900)->Unit(benchmark::kMillisecond);

}  // namespace
