#include "bench/experiment/experiment_figures.hpp"

#include <algorithm>

#include "bench/render/figure_inputs.hpp"
#include "bench/render/figures.hpp"
#include "core/statistics.hpp"

namespace sidestep::bench {
namespace fs = std::filesystem;

namespace {

/// The successes and trials of `method`'s rows whose axis values match `fixed` (axis index
/// -> value text) on every fixed axis.
render::HeatCell pooled(const std::vector<const SummaryRow*>& rows, const std::string& method,
                        const std::vector<std::pair<std::size_t, std::string>>& fixed) {
  render::HeatCell cell;
  for (const SummaryRow* r : rows) {
    if (r->method != method) continue;
    const bool match = std::all_of(fixed.begin(), fixed.end(), [&](const auto& f) {
      return f.first < r->axes.size() && r->axes[f.first].value.text == f.second;
    });
    if (!match) continue;
    cell.successes += r->successes;
    cell.trials += r->trials;
  }
  return cell;
}

bool is_numeric(const Sweep& axis) {
  return std::all_of(axis.values.begin(), axis.values.end(), [](const AxisValue& v) { return v.number.has_value(); });
}

std::string axis_title(const Sweep& axis) { return axis.label + (axis.unit.empty() ? "" : " [" + axis.unit + "]"); }

render::SuccessRateFigure axis_figure(const ExperimentSpec& spec, std::size_t a, const std::vector<const SummaryRow*>& rows) {
  const Sweep& axis = spec.sweeps[a];
  render::SuccessRateFigure fig;
  fig.title = spec.name + ": success rate against " + axis.label + ", pooled over the other axes (95 % Wilson)";
  fig.x_label = axis_title(axis);
  const bool numeric = is_numeric(axis);
  double lo = 0.0, hi = static_cast<double>(axis.values.size() - 1);
  if (numeric) {
    lo = hi = *axis.values.front().number;
    for (const AxisValue& v : axis.values) lo = std::min(lo, *v.number), hi = std::max(hi, *v.number);
  } else {
    for (const AxisValue& v : axis.values) fig.x_categories.push_back(v.text);
  }
  const double span = hi > lo ? hi - lo : 1.0;
  fig.dodge = 0.015 * span;
  fig.x_pad = numeric ? 0.06 * span : 0.5;
  for (const std::string& method : spec.methods) {
    render::SpeedSeries series{method, {}};
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      const render::HeatCell c = pooled(rows, method, {{a, axis.values[i].text}});
      const auto [wl, wh] = wilson_interval(c.successes, c.trials);
      const double x = numeric ? *axis.values[i].number : static_cast<double>(i);
      series.points.push_back(render::SpeedPoint{x, c.successes, c.trials, wl, wh});
    }
    std::sort(series.points.begin(), series.points.end(),
              [](const render::SpeedPoint& p, const render::SpeedPoint& q) { return p.speed < q.speed; });
    fig.series.push_back(std::move(series));
  }
  return fig;
}

render::HeatMapFigure pair_figure(const ExperimentSpec& spec, std::size_t ax, std::size_t ay,
                                  const std::vector<const SummaryRow*>& rows) {
  const Sweep &x = spec.sweeps[ax], &y = spec.sweeps[ay];
  render::HeatMapFigure fig;
  fig.title = spec.name + ": success rate by " + x.label + " and " + y.label +
              (spec.sweeps.size() > 2 ? ", pooled over the other axes" : "");
  fig.x_label = axis_title(x);
  fig.y_label = axis_title(y);
  for (const AxisValue& v : x.values) fig.x_values.push_back(v.text);
  for (const AxisValue& v : y.values) fig.y_values.push_back(v.text);
  for (const std::string& method : spec.methods) {
    render::HeatPanel panel{method, {}};
    for (const AxisValue& vy : y.values) {
      panel.cells.emplace_back();
      for (const AxisValue& vx : x.values) panel.cells.back().push_back(pooled(rows, method, {{ax, vx.text}, {ay, vy.text}}));
    }
    fig.panels.push_back(std::move(panel));
  }
  return fig;
}

}  // namespace

std::vector<fs::path> write_grid_figures(const fs::path& dir, const std::vector<ExperimentSpec>& specs,
                                         const std::vector<SummaryRow>& rows) {
  std::vector<fs::path> written;
  for (const ExperimentSpec& spec : specs) {
    if (spec.sweeps.size() < 2) continue;
    std::vector<const SummaryRow*> mine;
    for (const SummaryRow& r : rows)
      if (r.experiment == spec.name && !r.is_overall()) mine.push_back(&r);
    for (std::size_t a = 0; a < spec.sweeps.size(); ++a) {
      written.push_back(dir / (spec.name + "_success_by_" + spec.sweeps[a].label + ".svg"));
      render::write_svg(written.back(), render::success_rate_svg(axis_figure(spec, a, mine)));
    }
    for (std::size_t a = 0; a < spec.sweeps.size(); ++a)
      for (std::size_t b = a + 1; b < spec.sweeps.size(); ++b) {
        written.push_back(dir / (spec.name + "_heatmap_" + spec.sweeps[a].label + "_" + spec.sweeps[b].label + ".svg"));
        render::write_svg(written.back(), render::heatmap_svg(pair_figure(spec, a, b, mine)));
      }
  }
  return written;
}

}  // namespace sidestep::bench
