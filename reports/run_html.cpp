// `ergopop run --report`: the run as one HTML page.
#include <fmt/format.h>

#include <ergopop/version.hpp>

#include "models/body_model.hpp"
#include "reports/html_page.hpp"
#include "reports/html_report.hpp"
#include "reports/run_figures.hpp"
#include "reports/run_tables.hpp"
#include "reports/stick_figure.hpp"
#include "reports/study_json.hpp"
#include "reports/study_provenance.hpp"
#include "reports/table_formats.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

// One line per joint for whoever has to decide: the share at risk, the median endurance and reduction.
Table summary_table(const RunResult& r) {
  const double duration_s = r.study.task.duration_s;
  Table t{
      "summary",
      "At a glance",
      {},
      {{"joint", "label"},
       {fmt::format("cannot hold {:g} s", duration_s), "fraction_not_sustaining"},
       {"median MET [s]", "met_s_p50"},
       {fmt::format("median reduction at {:g} s (workers who hold)", duration_s), "reduction_at_end_p50"}},
      {},
      {}};
  for (const JointPopulation& j : r.population.joints) {
    const double met = j.met_s.percentiles[4];  // engine::kReportPercentiles[4] = 0.5
    const double reduction = j.reduction_at_end.percentiles[4];
    t.add_row(
        {Cell::text(j.label),
         Cell::number(j.fraction_not_sustaining, fmt::format("{:.1f} %", 100 * j.fraction_not_sustaining)),
         Cell::number(met, std::isfinite(met) ? fmt::format("{:.4g}", met) : "∞"),
         j.reduction_at_end.count > 0 ? Cell::number(reduction, fmt::format("{:.1f} %", 100 * reduction))
                                      : Cell::missing("no worker holds the task")});
  }
  return t;
}

void provenance(HtmlPage& page, const Study& s, const std::string& strength_provenance) {
  page.heading(2, "Study and provenance", "provenance");
  page.raw(html_table(study_table(s, strength_provenance, fmt::format("{} workers", s.workers))));
  page.raw(html_table(joint_models_table(s)));
  page.heading(3, "Assumptions this run rests on");
  std::string list = "<ul>\n";
  for (const std::string& a : run_assumptions(s)) list += fmt::format("<li>{}</li>\n", html_inline(a));
  page.raw(list + "</ul>\n");
  page.raw("<details><summary>The resolved study (as in the JSON output)</summary><pre>" +
           html_escape(study_to_json(s).dump(2)) + "</pre></details>\n");
}

void posture(HtmlPage& page, const Study& s) {
  page.heading(2, "Posture of the reference worker", "posture");
  const models::BodyModel body =
      models::BodyModel::build({s.population.reference_stature_m, s.population.reference_mass_kg});
  page.figure(
      stick_figure_svg("fig-posture", body, s.task.state),
      "The task's posture from the body model's forward kinematics, with the external loads as arrows.",
      "posture");
}

void joint_figures(HtmlPage& page, const RunResult& r, std::size_t j) {
  const std::string& label = r.population.joints[j].label;
  page.heading(2, fmt::format("Joint: {}", label), fmt::format("joint-{}", slug(label)));
  const auto add = [&](const Plot& plot, const std::string& caption) {
    page.figure(svg_plot(plot), caption, plot.id);
  };
  add(survival_plot(r, j),
      "Survival curve of MET: the share of the population whose maximum endurance time exceeds t; the dashed "
      "line is the task's duration.");
  add(strength_band_plot(r, j),
      "Normalized strength HS(t)/HS_max under the task's load, the population's median and bands (as the "
      "paper's figure \"Fatigue evaluation after drilling a hole\", for a population instead of one "
      "worker). Exhausted workers rank below every capacity: a band's edge drops to the axis (0 %) where its "
      "percentile is exhausted.");
  add(met_by_strength_plot(r, j),
      "MET of the reference worker against the strength percentile, for the fatigue-resistance rows of the "
      "grid (the paper's endurance figures).");
  const Plot met = met_histogram_plot(r, j);
  if (met.bars.empty())
    page.paragraph(
        "No MET histogram: this run's quantiles come from the streaming sketch (no stored outcomes).");
  else
    add(met, "Histogram of the population's maximum endurance time.");
  const Plot reduction = reduction_histogram_plot(r, j);
  if (reduction.bars.empty())
    page.paragraph(
        "No histogram of the reduction at the end: no worker holds the task, or no stored outcomes.");
  else
    add(reduction, "Histogram of the strength reduction at the task's end among the workers who hold it.");
}

}  // namespace

std::string render_run_html(const RunResult& r) {
  const Study& s = r.study;
  HtmlPage page(fmt::format("ergopop {}: {}", kVersion, s.name));
  page.heading(1, fmt::format("ergopop {}: {}", kVersion, s.name));
  if (!s.description.empty()) page.paragraph(s.description);
  if (r.shift) {  // a task of phases: its bands over the task, then its tables (reports/shift_tables.hpp)
    for (std::size_t j = 0; j < r.shift->joints.size(); ++j) {
      const Plot plot = shift_band_plot(r, j);
      page.figure(
          svg_plot(plot),
          "Normalized strength HS(t)/HS_max over the whole task: the population's median and bands, and "
          "the share of the workers exhausted by t (dashed). Exhausted workers are counted as "
          "exhausted, never as a strength: a band's edge drops to the axis (0 %) where its percentile is "
          "exhausted, and stays there (exhaustion is absorbing). Where the cycle ends in a rest, each "
          "reported cycle is drawn at the end of its work and at its end, after the rest: the curves "
          "follow the cycle's trough and its recovered peak.",
          plot.id);
      const Plot start = shift_start_plot(r, j);
      if (!start.series.empty())
        page.figure(svg_plot(start),
                    "The same over the first reporting interval, at the ends of cycles 1, 2, 5, 10, … (and "
                    "their ends of work): the first cycles, where the weakest workers exhaust.",
                    start.id);
    }
    page.raw(html_sections(run_document(r)));
    return page.finish();
  }
  // What a reader looks at first: who is at risk, the posture, the figures; then where it all comes from.
  page.raw(html_table(summary_table(r)));
  page.raw(html_table(at_risk_table(r.population, s.task.duration_s)));
  posture(page, s);
  for (std::size_t j = 0; j < r.population.joints.size(); ++j) joint_figures(page, r, j);
  provenance(page, s, r.strength_provenance);
  page.heading(2, "Every table of the text output", "tables");
  page.raw(html_sections(run_document(r)));
  return page.finish();
}

}  // namespace ergopop::reports
