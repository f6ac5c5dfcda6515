#include "reports/run_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

// The upper end of an axis: a little above the largest finite value, never empty.
double axis_top(const std::vector<double>& values, double floor_value) {
  double top = floor_value;
  for (double v : values)
    if (std::isfinite(v)) top = std::max(top, v);
  return top > 0.0 ? top * 1.05 : 1.0;
}

std::vector<double> scaled(std::vector<double> v, double factor) {
  for (double& x : v) x *= factor;
  return v;
}

// Percentile i (engine::kReportPercentiles: 1, 5, 10, 25, 50, 75, 90, 95, 99 %) of HS(t)/HS_max in percent at
// each time. An exhausted percentile (NaN, studies/runs/exhausted_percentiles.hpp) is drawn at 0: exhausted
// workers have no capacity left to report, so a band's edge drops to the axis where its percentile is
// exhausted, never closing the band across the times it skips.
std::vector<double> percentile_curve(const std::vector<PercentileValues>& at_times, std::size_t i) {
  std::vector<double> v;
  for (const PercentileValues& at : at_times) v.push_back(std::isnan(at[i]) ? 0.0 : 100.0 * at[i]);
  return v;
}

// The band names say what their edge at 0 means.
constexpr const char* kBandOuter = "5–95 % of workers; 0: exhausted";
constexpr const char* kBandInner = "25–75 % of workers; 0: exhausted";

Plot histogram_plot(const OutcomeHistogram& h, std::uint64_t total, std::string id, std::string title,
                    std::string x_label, double x_factor) {
  Plot p;
  p.id = std::move(id);
  p.title = std::move(title);
  p.x_label = std::move(x_label);
  p.y_label = fmt::format("share of the workers per bin [%]");
  if (h.empty() || total == 0) return p;
  PlotBars bars{"workers in the bin", {}, {}};
  double top = 0.0;
  for (std::size_t b = 0; b <= h.counts.size(); ++b)
    bars.edges.push_back(x_factor * (h.lower + b * h.bin_width));
  for (std::uint64_t c : h.counts) {
    bars.heights.push_back(100.0 * static_cast<double>(c) / static_cast<double>(total));
    top = std::max(top, bars.heights.back());
  }
  p.x_min = bars.edges.front();
  p.x_max = bars.edges.back();
  p.y_max = top > 0.0 ? top * 1.1 : 1.0;
  p.y_label = fmt::format("share of the workers per {:.3g}-wide bin [%]", x_factor * h.bin_width);
  p.bars.push_back(std::move(bars));
  return p;
}

}  // namespace

std::string slug(const std::string& label) {
  std::string out;
  for (char c : label) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (c >= 'A' && c <= 'Z') {
      out += static_cast<char>(c - 'A' + 'a');
    } else if (alnum) {
      out += c;
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "joint" : out;
}

SurvivalPoints survival_points(const JointPopulation& joint, const std::vector<double>& time_s,
                               std::uint64_t workers) {
  std::vector<std::pair<double, double>> points{{0.0, 1.0}};
  const double n = static_cast<double>(workers);
  const OutcomeHistogram& h = joint.met_histogram;
  if (!h.empty() && workers > 0) {
    // Bins are [a, b): after the bins up to b, the workers left are those with MET ≥ b.
    std::uint64_t below = h.below;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
      below += h.counts[b];
      points.emplace_back(h.lower + (b + 1) * h.bin_width, 1.0 - static_cast<double>(below) / n);
    }
  } else {
    for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i)
      points.emplace_back(joint.met_s.percentiles[i], 1.0 - engine::kReportPercentiles[i]);
  }
  // Exhausted by t means MET < t (studies/runs/population_summary.hpp).
  for (std::size_t t = 0; t < time_s.size() && t < joint.fraction_exhausted.size(); ++t)
    if (time_s[t] > 0.0) points.emplace_back(time_s[t], 1.0 - joint.fraction_exhausted[t]);
  std::stable_sort(points.begin(), points.end(), [](auto& a, auto& b) { return a.first < b.first; });
  SurvivalPoints out;
  for (const auto& [t, s] : points) {
    if (!std::isfinite(t)) continue;
    out.time_s.push_back(t);
    out.share.push_back(s);
  }
  return out;
}

Plot survival_plot(const RunResult& result, std::size_t joint) {
  const JointPopulation& j = result.population.joints[joint];
  const double duration_s = result.study.task.duration_s;
  const SurvivalPoints s = survival_points(j, result.population.time_s, result.population.workers);
  Plot p;
  p.id = fmt::format("fig-{}-survival", slug(j.label));
  p.title = fmt::format("{}: workers still holding the task", j.label);
  p.subtitle = fmt::format("{:.1f} % of the {} workers cannot hold {:g} s", 100.0 * j.fraction_not_sustaining,
                           result.population.workers, duration_s);
  p.x_label = "time under the task [s]";
  p.y_label = "workers still able to hold [%]";
  p.x_max = std::max(s.time_s.back(), duration_s) * 1.02;
  p.y_max = 100.0;
  p.series.push_back(
      {"still holding (MET > t)", s.time_s, scaled(s.share, 100.0), LineStyle::solid, Marker::none, false});
  p.markers.push_back({duration_s, fmt::format("task T = {:g} s", duration_s)});
  return p;
}

Plot strength_band_plot(const RunResult& result, std::size_t joint) {
  const JointPopulation& j = result.population.joints[joint];
  const std::vector<double>& t = result.population.time_s;
  const auto column = [&](std::size_t i) { return percentile_curve(j.normalized_strength, i); };
  Plot p;
  p.id = fmt::format("fig-{}-strength", slug(j.label));
  p.title = fmt::format("{}: HS(t)/HS_max of the population", j.label);
  p.x_label = "time [s]";
  p.y_label = "HS(t)/HS_max [%]";
  p.x_max = t.empty() ? 1.0 : t.back();
  p.y_max = 100.0;
  p.bands.push_back({kBandOuter, t, column(1), column(7), 222});
  p.bands.push_back({kBandInner, t, column(3), column(5), 170});
  p.series.push_back({"median worker", t, column(4), LineStyle::solid, Marker::circle, false});
  for (const JointGrid& g : result.grid.joints)
    if (g.label == j.label)
      p.series.push_back({"mean worker (m̄, S)", result.grid.time_s, scaled(g.normalized_strength, 100.0),
                          LineStyle::dashed, Marker::square, false});
  return p;
}

namespace {

// A cycle that ends in a rest is reported at the end of its work and at its end (studies/input/
// reporting_times.hpp): the first are its troughs, the others its recovered peaks. 0 when it ends otherwise.
double closing_rest_s(const TaskSpec& task) {
  if (task.phases.empty() || task.cycle_repeat < 2 || task.phases.back().kind != TaskPhase::Kind::rest)
    return 0.0;
  return task.phases.back().duration_s;
}

bool is_work_end(double t, double cycle_s, double rest_s) {
  const double k = (t + rest_s) / cycle_s;
  return rest_s > 0.0 && t > 0.0 && std::abs(k - std::round(k)) <= 1e-9 * std::max(1.0, k);
}

// The points of `values` (one per reporting time) at the times `keep` selects, up to `until`.
template <class Keep>
std::pair<std::vector<double>, std::vector<double>> points(const std::vector<double>& t,
                                                           const std::vector<double>& values, Keep keep,
                                                           double until) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (std::size_t i = 0; i < t.size() && i < values.size(); ++i)
    if (t[i] <= until * (1 + 1e-9) && keep(i)) {
      out.first.push_back(t[i]);
      out.second.push_back(values[i]);
    }
  return out;
}

// The shift's figure up to `until`: the bands and the median at the cycles' troughs (the end of their work)
// when the cycle ends in a rest, the median after the rest apart, so the curves are the trough-to-peak
// envelope of the cycles rather than a zigzag between them.
Plot shift_plot(const RunResult& result, std::size_t joint, double until) {
  const ShiftSummary& shift = *result.shift;
  const ShiftJoint& j = shift.joints[joint];
  const std::vector<double>& t = shift.time_s;
  const double rest_s = closing_rest_s(result.study.task);
  const auto trough = [&](std::size_t i) { return t[i] == 0.0 || is_work_end(t[i], shift.cycle_s, rest_s); };
  const auto peak = [&](std::size_t i) { return !is_work_end(t[i], shift.cycle_s, rest_s); };
  const auto column = [&](std::size_t i) {
    return points(t, percentile_curve(j.capacity, i), trough, until);
  };
  Plot p;
  p.x_label = "time [s]";
  p.y_label = "HS(t)/HS_max, workers exhausted [%]";
  p.x_max = t.empty() ? 1.0 : std::min(until, t.back());
  p.y_max = 100.0;
  const char* at = rest_s > 0.0 ? ", work end" : "";
  const auto [x, p5] = column(1);
  p.bands.push_back({fmt::format("5–95 %{}; 0: exhausted", at), x, p5, column(7).second, 222});
  p.bands.push_back({fmt::format("25–75 %{}; 0: exhausted", at), x, column(3).second, column(5).second, 170});
  p.series.push_back(
      {fmt::format("median worker{}", at), x, column(4).second, LineStyle::solid, Marker::circle, false});
  if (rest_s > 0.0) {
    const auto [xp, median] = points(t, percentile_curve(j.capacity, 4), peak, until);
    p.series.push_back({"median worker, after rest", xp, median, LineStyle::dotted, Marker::square, false});
  }
  const auto [xe, exhausted] = points(
      t, scaled(j.fraction_exhausted, 100.0), [](std::size_t) { return true; }, until);
  p.series.push_back({"workers exhausted by t", xe, exhausted, LineStyle::dashed, Marker::none, true});
  return p;
}

}  // namespace

Plot shift_band_plot(const RunResult& result, std::size_t joint) {
  const ShiftSummary& shift = *result.shift;
  const ShiftJoint& j = shift.joints[joint];
  Plot p = shift_plot(result, joint, shift.time_s.empty() ? 0.0 : shift.time_s.back());
  p.id = fmt::format("fig-{}-shift", slug(j.label));
  p.title = fmt::format("{}: HS(t)/HS_max over the task", j.label);
  p.subtitle = fmt::format("{} cycles of {:g} s; {:.1f} % of the {} workers exhausted by the end",
                           shift.cycles, shift.cycle_s, 100.0 * j.fraction_exhausted.back(), shift.workers);
  return p;
}

Plot shift_start_plot(const RunResult& result, std::size_t joint) {
  const ShiftSummary& shift = *result.shift;
  const ShiftJoint& j = shift.joints[joint];
  const double interval_s = result.study.task.reporting_interval_s;
  std::size_t count = 0;
  while (count < shift.time_s.size() && shift.time_s[count] <= interval_s * (1 + 1e-9)) ++count;
  if (count < 3 || shift.cycles < 2) return Plot{};
  Plot p = shift_plot(result, joint, interval_s);
  p.id = fmt::format("fig-{}-shift-start", slug(j.label));
  p.title = fmt::format("{}: the first {:g} s", j.label, interval_s);
  const double cycles = std::floor(interval_s / shift.cycle_s + 1e-9);
  p.subtitle = fmt::format("{:g} cycles of {:g} s; {:.1f} % of the workers exhausted by {:g} s", cycles,
                           shift.cycle_s, 100.0 * j.fraction_exhausted[count - 1], shift.time_s[count - 1]);
  return p;
}

Plot met_by_strength_plot(const RunResult& result, std::size_t joint) {
  const StrengthPercentileCurve& curve = result.met_by_strength;
  const JointGrid& g = curve.grid.joints[joint];
  Plot p;
  p.id = fmt::format("fig-{}-met-by-strength", slug(g.label));
  p.title = fmt::format("{}: MET against strength percentile", g.label);
  p.subtitle = "the reference worker at strength S + z_p·σ, one curve per fatigue resistance";
  p.x_label = "strength percentile [%]";
  p.y_label = "maximum endurance time MET [s]";
  p.x_min = 0.0;
  p.x_max = 100.0;
  const std::vector<double> x = scaled(curve.percentiles, 100.0);
  constexpr LineStyle kStyles[] = {LineStyle::dashed, LineStyle::solid, LineStyle::dotted,
                                   LineStyle::dash_dot};
  std::vector<double> all;
  for (std::size_t r = 0; r < g.met_s.size(); ++r) {
    const double k = curve.grid.met_resistance_sigmas[r];
    std::string name = k == 0.0 ? std::string("m̄") : fmt::format("m̄{}{:g}σ", k > 0 ? "+" : "−", std::abs(k));
    if (std::abs(k) == 1.0) name = fmt::format("m̄{}σ", k > 0 ? "+" : "−");
    const bool endless =
        std::none_of(g.met_s[r].begin(), g.met_s[r].end(), [](double v) { return std::isfinite(v); });
    p.series.push_back(
        {fmt::format("{} = {:.3f} min{}", name, g.met_resistance_min[r], endless ? " (∞)" : ""), x,
         g.met_s[r], kStyles[r % 4], Marker::none, false});
    all.insert(all.end(), g.met_s[r].begin(), g.met_s[r].end());
  }
  const double duration_s = result.study.task.duration_s;
  p.y_max = axis_top(all, duration_s);
  p.series.push_back({fmt::format("task duration {:g} s", duration_s),
                      {0.0, 100.0},
                      {duration_s, duration_s},
                      LineStyle::dash_dot,
                      Marker::triangle,
                      false});
  return p;
}

Plot met_histogram_plot(const RunResult& result, std::size_t joint) {
  const JointPopulation& j = result.population.joints[joint];
  const double duration_s = result.study.task.duration_s;
  const OutcomeHistogram& h = j.met_histogram;
  const std::uint64_t workers = result.population.workers;
  Plot p = histogram_plot(h, workers, fmt::format("fig-{}-met-histogram", slug(j.label)),
                          fmt::format("{}: MET of the population", j.label), "maximum endurance time MET [s]",
                          1.0);
  p.subtitle =
      fmt::format("{:.1f} % of the workers beyond the 99th percentile are not drawn",
                  workers == 0 ? 0.0 : 100.0 * static_cast<double>(h.above) / static_cast<double>(workers));
  p.markers.push_back({duration_s, fmt::format("task T = {:g} s", duration_s)});
  return p;
}

Plot reduction_histogram_plot(const RunResult& result, std::size_t joint) {
  const JointPopulation& j = result.population.joints[joint];
  const double duration_s = result.study.task.duration_s;
  Plot p =
      histogram_plot(j.reduction_histogram, j.reduction_at_end.count,
                     fmt::format("fig-{}-reduction-histogram", slug(j.label)),
                     fmt::format("{}: strength reduction at the task's end", j.label),
                     fmt::format("reduction (HS_max − HS_T)/HS_max at T = {:g} s [%]", duration_s), 100.0);
  p.subtitle = fmt::format("the {} workers who hold the task {:g} s", j.reduction_at_end.count, duration_s);
  return p;
}

}  // namespace ergopop::reports
